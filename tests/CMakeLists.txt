find_package(doctest REQUIRED)

# One doctest main shared by every test executable.
add_library(turgor_test_main OBJECT test_main.cpp)
target_link_libraries(turgor_test_main PUBLIC turgor::turgor doctest::doctest)
target_compile_definitions(turgor_test_main PUBLIC TURGOR_ENABLE_ASSERTS)

# One executable per test file, mirroring include/turgor/<module>/<name>.hpp.
# Files under tests/<module>/ are labelled "fast"; those whose name ends in _physics are
# labelled "physics" (they relax whole cells and take seconds, still at coarse resolution).
file(GLOB_RECURSE TURGOR_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER TURGOR_TEST_SOURCES EXCLUDE REGEX "/package/")
foreach(src IN LISTS TURGOR_TEST_SOURCES)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cpp$" "" stem ${rel})
  string(REPLACE "/" "_" name ${stem})
  set(exe test_${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE turgor_test_main)
  turgor_set_warnings(${exe})
  add_test(NAME ${name} COMMAND ${exe})
  if(name MATCHES "_physics$")
    set_tests_properties(${name} PROPERTIES LABELS "physics")
  else()
    set_tests_properties(${name} PROPERTIES LABELS "fast")
  endif()
endforeach()

add_subdirectory(package)

# Every public header compiles on its own (STYLE.md habit 9): one generated translation unit
# per header, built as part of the test tree.
file(GLOB_RECURSE TURGOR_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/turgor/*.hpp)
set(header_sources)
foreach(header IN LISTS TURGOR_PUBLIC_HEADERS)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/include ${header})
  string(MAKE_C_IDENTIFIER ${rel} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "#include <${rel}>\n")
  list(APPEND header_sources ${src})
endforeach()
add_library(turgor_header_check OBJECT ${header_sources})
target_link_libraries(turgor_header_check PRIVATE turgor::turgor)
turgor_set_warnings(turgor_header_check)
