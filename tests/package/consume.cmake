# Script mode: make turgor available to the consumer project in one of these ways, then build
# and run it. Any failing step fails the test.
#   MODE=installed     install into a scratch prefix, find_package from there
#   MODE=build_tree    find_package from the build tree's export
#   MODE=subdirectory  add_subdirectory(<turgor source>) inside the consumer
#   MODE=no_toml       toml++ hidden: COMPONENTS scene must fail with a message naming toml++,
#                      and plain find_package(turgor) must still work
# WITH_SCENE=ON also builds and runs the consumer of turgor::scene.
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
set(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${SCRATCH}/build -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
if(MODE STREQUAL "installed")
  run_step(${CMAKE_COMMAND} --install ${TURGOR_BUILD_DIR} --prefix ${SCRATCH}/prefix)
  list(APPEND configure -DCMAKE_PREFIX_PATH=${SCRATCH}/prefix)
elseif(MODE STREQUAL "subdirectory")
  list(APPEND configure -DTURGOR_SOURCE_DIR=${TURGOR_SOURCE_DIR})
elseif(MODE STREQUAL "no_toml")
  # A folder without toml++/toml.h: the config file must refuse the component, by name.
  file(MAKE_DIRECTORY ${SCRATCH}/empty)
  execute_process(COMMAND ${configure} -Dturgor_DIR=${TURGOR_BUILD_DIR} -DWITH_SCENE=ON
      -DTURGOR_TOMLPLUSPLUS_INCLUDE_DIR=${SCRATCH}/empty
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "find_package(turgor COMPONENTS scene) succeeded without toml++")
  endif()
  string(FIND "${out}${err}" "libtomlplusplus-dev" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the refusal does not say that toml++ is missing:\n${out}\n${err}")
  endif()
  file(REMOVE_RECURSE ${SCRATCH}/build)
  list(APPEND configure -Dturgor_DIR=${TURGOR_BUILD_DIR} -DTURGOR_TOMLPLUSPLUS_INCLUDE_DIR=${SCRATCH}/empty)
  set(WITH_SCENE OFF)
else()
  list(APPEND configure -Dturgor_DIR=${TURGOR_BUILD_DIR})
endif()
run_step(${configure} -DWITH_SCENE=${WITH_SCENE})
run_step(${CMAKE_COMMAND} --build ${SCRATCH}/build)
set(programs turgor_consumer)
if(WITH_SCENE)
  list(APPEND programs turgor_scene_consumer)
endif()
foreach(program IN LISTS programs)
  find_program(exe_${program} ${program} PATHS ${SCRATCH}/build NO_DEFAULT_PATH REQUIRED)
  run_step(${exe_${program}})
endforeach()
