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
list(FILTER TURGOR_TEST_SOURCES EXCLUDE REGEX "/fuzz/")  # built below, not doctest files
list(FILTER TURGOR_TEST_SOURCES EXCLUDE REGEX "/scene/scene_doc\\.cpp$")  # a program, below
if(NOT TARGET turgor::scene)
  list(FILTER TURGOR_TEST_SOURCES EXCLUDE REGEX "/scene/")  # needs toml++
endif()
foreach(src IN LISTS TURGOR_TEST_SOURCES)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cpp$" "" stem ${rel})
  string(REPLACE "/" "_" name ${stem})
  set(exe test_${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE turgor_test_main)
  if(rel MATCHES "^scene/")
    target_link_libraries(${exe} PRIVATE turgor::scene)
  endif()
  if(rel MATCHES "^bench/")
    # tests of the benchmarks' own fixtures (bench/fluid_block.hpp, not a library header)
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  endif()
  turgor_set_warnings(${exe})
  add_test(NAME ${name} COMMAND ${exe})
  # ctest runs tests side by side (-j nproc). Two tests that each spin up an OpenMP team on a
  # 2-core machine oversubscribe it, and spinning threads then slowed a tissue test from 19 s
  # to minutes. Tests that compare thread counts set them explicitly (omp_set_num_threads).
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  if(name MATCHES "_physics$")
    set_tests_properties(${name} PROPERTIES LABELS "physics")
  else()
    set_tests_properties(${name} PROPERTIES LABELS "fast")
  endif()
endforeach()

add_subdirectory(package)

# Every public header compiles on its own (one component per header, each usable alone): one
# generated translation unit per header, built as part of the test tree.
file(GLOB_RECURSE TURGOR_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/turgor/*.hpp)
if(NOT TARGET turgor::scene)
  list(FILTER TURGOR_PUBLIC_HEADERS EXCLUDE REGEX "/turgor/scene/")  # the optional component
endif()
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
if(TARGET turgor::scene)
  target_link_libraries(turgor_header_check PRIVATE turgor::scene)
endif()

# The scene parser's fuzz target (tests/fuzz/scene_fuzz.cpp). With any compiler its corpus is
# replayed as a fast test by a plain main; with TURGOR_BUILD_FUZZERS=ON (clang++) it is also
# built as a libFuzzer binary, run by scripts/fuzz.sh.
if(TARGET turgor::scene)
  add_executable(scene_fuzz_replay fuzz/scene_fuzz.cpp fuzz/replay_main.cpp)
  target_link_libraries(scene_fuzz_replay PRIVATE turgor::scene)
  turgor_set_warnings(scene_fuzz_replay)
  add_test(NAME fuzz_scene_corpus COMMAND scene_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  set_tests_properties(fuzz_scene_corpus PROPERTIES LABELS "fast")
  if(TURGOR_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "TURGOR_BUILD_FUZZERS needs clang++ (libFuzzer); configure with "
                          "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
    endif()
    set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    add_executable(scene_fuzz fuzz/scene_fuzz.cpp)
    target_link_libraries(scene_fuzz PRIVATE turgor::scene)
    target_compile_options(scene_fuzz PRIVATE ${fuzz_flags} -g)
    target_link_options(scene_fuzz PRIVATE ${fuzz_flags})
    turgor_set_warnings(scene_fuzz)
  endif()
endif()

# docs/scene.md is generated from the parameter field tables by scene_doc; the test fails when
# the committed file differs, and update_scene_doc rewrites it.
if(TARGET turgor::scene)
  add_executable(scene_doc scene/scene_doc.cpp)
  target_link_libraries(scene_doc PRIVATE turgor::scene)
  turgor_set_warnings(scene_doc)
  add_test(NAME scene_doc_current
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:scene_doc> -DDOC=${PROJECT_SOURCE_DIR}/docs/scene.md
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scene.md -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/scene/doc_check.cmake)
  set_tests_properties(scene_doc_current PROPERTIES LABELS "fast")
  add_custom_target(update_scene_doc
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:scene_doc> -DDOC=${PROJECT_SOURCE_DIR}/docs/scene.md
      -DUPDATE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/scene/doc_check.cmake
    DEPENDS scene_doc COMMENT "Writing docs/scene.md from the parameter field tables" VERBATIM)
endif()
if(NOT TARGET turgor::scene AND TURGOR_BUILD_FUZZERS)
  message(FATAL_ERROR "TURGOR_BUILD_FUZZERS needs toml++ (libtomlplusplus-dev)")
endif()
turgor_set_warnings(turgor_header_check)

# The library example of README.md is compiled and run as a test, so the README and the code
# cannot drift apart: the ```cpp block between the markers below is written to the build tree
# at configure time (and again whenever README.md changes).
set(readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${readme})
file(READ ${readme} readme_text)
string(FIND "${readme_text}" "<!-- readme-example begin -->" readme_begin)
string(FIND "${readme_text}" "<!-- readme-example end -->" readme_end)
if(readme_begin EQUAL -1 OR readme_end LESS readme_begin)
  message(FATAL_ERROR "README.md: no code between <!-- readme-example begin --> and <!-- readme-example end -->")
endif()
math(EXPR readme_length "${readme_end} - ${readme_begin}")
string(SUBSTRING "${readme_text}" ${readme_begin} ${readme_length} readme_example)
string(REGEX REPLACE "^[^\n]*\n```cpp\n" "" readme_example "${readme_example}")
string(REGEX REPLACE "```[ \n]*$" "" readme_example "${readme_example}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp CONTENT "${readme_example}" @ONLY)
add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(readme_example PRIVATE turgor::turgor)
turgor_set_warnings(readme_example)
add_test(NAME readme_example COMMAND readme_example)
set_tests_properties(readme_example PROPERTIES LABELS "fast"
                     ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
