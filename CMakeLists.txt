cmake_minimum_required(VERSION 3.20)
# The version lives in include/turgor/config.hpp only; read it from there.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/turgor/config.hpp turgor_version_lines
  REGEX "^#define TURGOR_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define TURGOR_VERSION_${part} ([0-9]+).*" "\\1" turgor_version_${part}
    "${turgor_version_lines}")
endforeach()
project(turgor VERSION ${turgor_version_MAJOR}.${turgor_version_MINOR}.${turgor_version_PATCH}
  DESCRIPTION "Header-only SPH-DEM simulation of drying plant cells and tissues"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TURGOR_IS_TOP_LEVEL ON)
else()
  set(TURGOR_IS_TOP_LEVEL OFF)
endif()

option(TURGOR_BUILD_TESTS "Build the turgor test suite" ${TURGOR_IS_TOP_LEVEL})
option(TURGOR_BUILD_EXAMPLES "Build the turgor example programs" ${TURGOR_IS_TOP_LEVEL})
option(TURGOR_BUILD_BENCHMARKS "Build the turgor microbenchmarks" ${TURGOR_IS_TOP_LEVEL})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Threads over the cells of a tissue when OpenMP is there; everything works without it.
option(TURGOR_USE_OPENMP "Parallelise tissue steps over cells with OpenMP when available" ON)
if(TURGOR_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()

# The library: header-only, so an INTERFACE target. Nothing here sets warnings, sanitizers
# or -march: those belong to the project's own test/bench/example targets (cmake/TurgorWarnings.cmake).
add_library(turgor INTERFACE)
add_library(turgor::turgor ALIAS turgor)
target_compile_features(turgor INTERFACE cxx_std_20)
target_include_directories(turgor INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(turgor INTERFACE Eigen3::Eigen)
set(TURGOR_WITH_OPENMP OFF)
if(TURGOR_USE_OPENMP AND OpenMP_CXX_FOUND)
  target_link_libraries(turgor INTERFACE OpenMP::OpenMP_CXX)
  set(TURGOR_WITH_OPENMP ON)
endif()

# Optional component turgor::scene: scene files (include/turgor/scene/) need toml++ (Debian
# libtomlplusplus-dev). It is used header-only (TOML_HEADER_ONLY=1), not through the package's
# CMake target, which links its shared library: instrumented builds (sanitizers, the fuzzer)
# then compile the parser with the same flags as the code that calls it. turgor::turgor itself
# still needs only Eigen. The installed package finds toml++ again when a consumer asks for the
# component (cmake/turgorConfig.cmake.in), so no path of this machine is exported.
find_path(TURGOR_TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h
  DOC "Folder holding toml++/toml.h (Debian libtomlplusplus-dev), for turgor::scene")
if(TURGOR_TOMLPLUSPLUS_INCLUDE_DIR AND EXISTS "${TURGOR_TOMLPLUSPLUS_INCLUDE_DIR}/toml++/toml.h")
  add_library(turgor_scene INTERFACE)
  add_library(turgor::scene ALIAS turgor_scene)
  set_target_properties(turgor_scene PROPERTIES EXPORT_NAME scene)
  target_link_libraries(turgor_scene INTERFACE turgor::turgor)
  target_include_directories(turgor_scene SYSTEM INTERFACE
    $<BUILD_INTERFACE:${TURGOR_TOMLPLUSPLUS_INCLUDE_DIR}>)
  target_compile_definitions(turgor_scene INTERFACE TOML_HEADER_ONLY=1)
  set(TURGOR_WITH_SCENE ON)
else()
  set(TURGOR_WITH_SCENE OFF)
  message(STATUS "turgor: toml++ not found (libtomlplusplus-dev): no turgor::scene, no scene tests")
endif()
# libFuzzer target for the scene parser (tests/fuzz, scripts/fuzz.sh); needs clang++.
option(TURGOR_BUILD_FUZZERS "Build the libFuzzer targets (clang++ only)" OFF)

# Package export: find_package(turgor CONFIG REQUIRED [COMPONENTS scene]) from an install
# prefix or the build tree. turgor::scene is its own export set, loaded by the config file only
# when toml++ is found.
set(TURGOR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/turgor)
install(TARGETS turgor EXPORT turgorTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT turgorTargets NAMESPACE turgor:: DESTINATION ${TURGOR_CMAKE_DIR})
export(EXPORT turgorTargets NAMESPACE turgor:: FILE ${PROJECT_BINARY_DIR}/turgorTargets.cmake)
if(TURGOR_WITH_SCENE)
  install(TARGETS turgor_scene EXPORT turgorSceneTargets)
  install(EXPORT turgorSceneTargets NAMESPACE turgor:: DESTINATION ${TURGOR_CMAKE_DIR})
  export(EXPORT turgorSceneTargets NAMESPACE turgor:: FILE ${PROJECT_BINARY_DIR}/turgorSceneTargets.cmake)
endif()
configure_package_config_file(cmake/turgorConfig.cmake.in
  ${PROJECT_BINARY_DIR}/turgorConfig.cmake INSTALL_DESTINATION ${TURGOR_CMAKE_DIR})
# ARCH_INDEPENDENT: a header-only package fits 32- and 64-bit consumers alike.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/turgorConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/turgorConfig.cmake ${PROJECT_BINARY_DIR}/turgorConfigVersion.cmake
  DESTINATION ${TURGOR_CMAKE_DIR})

if(TURGOR_BUILD_TESTS OR TURGOR_BUILD_EXAMPLES OR TURGOR_BUILD_BENCHMARKS)
  include(cmake/TurgorWarnings.cmake)
endif()

if(TURGOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TURGOR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TURGOR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
