cmake_minimum_required(VERSION 3.20)
project(turgor_consumer LANGUAGES CXX)
# A downstream project. TURGOR_SOURCE_DIR set: turgor as a subdirectory (add_subdirectory);
# otherwise the installed or build-tree package (find_package). WITH_SCENE: also the optional
# scene component, turgor::scene.
option(WITH_SCENE "Use turgor::scene too" OFF)
if(TURGOR_SOURCE_DIR)
  add_subdirectory(${TURGOR_SOURCE_DIR} turgor)
elseif(WITH_SCENE)
  find_package(turgor 0.4 CONFIG REQUIRED COMPONENTS scene)
else()
  find_package(turgor 0.4 CONFIG REQUIRED)
endif()
add_executable(turgor_consumer main.cpp)
target_link_libraries(turgor_consumer PRIVATE turgor::turgor)
if(WITH_SCENE)
  add_executable(turgor_scene_consumer scene.cpp)
  target_link_libraries(turgor_scene_consumer PRIVATE turgor::scene)
endif()
