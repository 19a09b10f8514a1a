# The package as a consumer uses it: install turgor into a scratch prefix, then configure,
# build and run a ten-line project that calls find_package(turgor CONFIG REQUIRED); and the
# same consumer against the build tree's export.
set(consumer_src ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
add_test(NAME package_find_installed
  COMMAND ${CMAKE_COMMAND}
    -DTURGOR_BUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE=${consumer_src}
    -DSCRATCH=${scratch}/installed -DMODE=installed
    -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
add_test(NAME package_find_build_tree
  COMMAND ${CMAKE_COMMAND}
    -DTURGOR_BUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_SOURCE=${consumer_src}
    -DSCRATCH=${scratch}/build_tree -DMODE=build_tree
    -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
set_tests_properties(package_find_installed package_find_build_tree PROPERTIES LABELS "fast;package")
