find_package(CLI11 REQUIRED)
# The example programs read scene files (--scene): they need toml++.
if(NOT TARGET turgor::scene)
  message(FATAL_ERROR "the examples read TOML scene files and need toml++ (Debian "
                      "libtomlplusplus-dev, scripts/install-deps.sh); or pass -DTURGOR_BUILD_EXAMPLES=OFF")
endif()

add_executable(single_cell single_cell/main.cpp)
target_link_libraries(single_cell PRIVATE turgor::turgor turgor::scene CLI11::CLI11)
turgor_set_warnings(single_cell)
target_compile_definitions(single_cell PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(case_hardening_study case_hardening_study/main.cpp)
target_link_libraries(case_hardening_study PRIVATE turgor::turgor turgor::scene CLI11::CLI11)
turgor_set_warnings(case_hardening_study)
target_compile_definitions(case_hardening_study PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

# Scene files through the program: --print-scene round trip, option overrides, refused files.
if(TURGOR_BUILD_TESTS)
  add_test(NAME scene_single_cell_cli
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:single_cell>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/scene_cli_scratch
      -P ${PROJECT_SOURCE_DIR}/tests/scene/cli.cmake)
  set_tests_properties(scene_single_cell_cli PROPERTIES LABELS "fast")
endif()

# The study interrupted by SIGINT keeps its finished states and --resume completes it with the
# same output as an uninterrupted run (tests/study/resume.sh).
if(TURGOR_BUILD_TESTS)
  add_test(NAME study_interrupt_resume
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/study/resume.sh $<TARGET_FILE:case_hardening_study>
      ${CMAKE_CURRENT_BINARY_DIR}/resume_scratch)
  set_tests_properties(study_interrupt_resume PROPERTIES LABELS "physics" TIMEOUT 600
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endif()

# The extreme cases of docs/extremes.md at full resolution (tests/cell/extremes_physics.cpp runs
# them coarse).
add_executable(extremes extremes/main.cpp)
target_link_libraries(extremes PRIVATE turgor::turgor turgor::scene CLI11::CLI11)
turgor_set_warnings(extremes)

# What each numerical setting costs and buys (README "Speed and accuracy").
add_executable(speed_accuracy speed_accuracy/main.cpp)
target_link_libraries(speed_accuracy PRIVATE turgor::turgor turgor::scene CLI11::CLI11)
turgor_set_warnings(speed_accuracy)
target_compile_definitions(speed_accuracy PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
if(TURGOR_BUILD_TESTS)
  add_test(NAME speed_accuracy_smoke
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/speed_accuracy/smoke.sh $<TARGET_FILE:speed_accuracy>
      ${CMAKE_CURRENT_BINARY_DIR}/speed_accuracy_scratch)
  set_tests_properties(speed_accuracy_smoke PROPERTIES LABELS "physics" TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endif()
