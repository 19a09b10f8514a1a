# The package as a consumer uses it: a ten-line project (consumer/) that builds against
# turgor::turgor and, when turgor has it, turgor::scene, found three ways: installed into a
# scratch prefix (find_package), the build tree's export (find_package), and turgor's source as
# a subdirectory (add_subdirectory). A fourth test hides toml++ from the package.
set(consumer_src ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(package_tests)
foreach(mode installed build_tree subdirectory no_toml)
  if(mode STREQUAL "no_toml" AND NOT TARGET turgor::scene)
    continue()
  endif()
  set(test package_find_${mode})  # package_find_installed, package_find_build_tree
  if(mode STREQUAL "subdirectory")
    set(test package_add_subdirectory)
  elseif(mode STREQUAL "no_toml")
    set(test package_scene_without_toml)
  endif()
  add_test(NAME ${test}
    COMMAND ${CMAKE_COMMAND}
      -DTURGOR_BUILD_DIR=${PROJECT_BINARY_DIR} -DTURGOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DCONSUMER_SOURCE=${consumer_src} -DSCRATCH=${scratch}/${mode} -DMODE=${mode}
      -DWITH_SCENE=$<IF:$<TARGET_EXISTS:turgor::scene>,ON,OFF>
      -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
  list(APPEND package_tests ${test})
endforeach()
set_tests_properties(${package_tests} PROPERTIES LABELS "fast;package")
