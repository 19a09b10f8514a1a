find_package(CLI11 REQUIRED)
# The example programs read scene files (--scene): they need toml++.
if(NOT TARGET turgor::scene)
  message(FATAL_ERROR "the examples read TOML scene files and need toml++ (Debian "
                      "libtomlplusplus-dev, scripts/install-deps.sh); or pass -DTURGOR_BUILD_EXAMPLES=OFF")
endif()

# One example program: examples/<name>/main.cpp, with the scripts folder it calls for figures.
function(turgor_add_example name)
  add_executable(${name} ${name}/main.cpp)
  target_link_libraries(${name} PRIVATE turgor::turgor turgor::scene CLI11::CLI11)
  turgor_set_warnings(${name})
  target_compile_definitions(${name} PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
endfunction()

# A shell test of an example program: bash SCRIPT EXE SCRATCH_DIR, one OpenMP thread.
function(turgor_add_script_test name script example)
  if(TURGOR_BUILD_TESTS)
    add_test(NAME ${name}
      COMMAND bash ${PROJECT_SOURCE_DIR}/${script} $<TARGET_FILE:${example}>
        ${CMAKE_CURRENT_BINARY_DIR}/${name}_scratch)
    set_tests_properties(${name} PROPERTIES LABELS "physics" TIMEOUT 600
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endif()
endfunction()

turgor_add_example(single_cell)
turgor_add_example(case_hardening_study)
# The extreme cases of docs/extremes.md at full resolution (tests/cell/extremes_physics.cpp runs
# them coarse).
turgor_add_example(extremes)
# What each numerical setting costs and buys (docs/speed_accuracy.md).
turgor_add_example(speed_accuracy)
# Drying in time: water transport between cells with a mechanical equilibrium per step (docs/transport.md).
turgor_add_example(drying_in_time)
# The transport's L_p and h_m fitted to an apple slice's drying curve (docs/transport.md §8).
turgor_add_example(calibrate_transport)
# One turgid cell's water capacity against the round cell's, taken apart (docs/transport.md §3).
turgor_add_example(capacity_check)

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
turgor_add_script_test(study_interrupt_resume tests/study/resume.sh case_hardening_study)
# speed_accuracy end to end at a tiny resolution (tests/speed_accuracy/smoke.sh).
turgor_add_script_test(speed_accuracy_smoke tests/speed_accuracy/smoke.sh speed_accuracy)
# drying_in_time end to end: columns, water balance, bad input, stop and --resume (tests/drying/smoke.sh).
turgor_add_script_test(drying_in_time_smoke tests/drying/smoke.sh drying_in_time)
# capacity_check at 24 wall particles: its output line, the column's per-cell lines, bad options
# refused (tests/capacity_check/smoke.sh).
turgor_add_script_test(capacity_check_smoke tests/capacity_check/smoke.sh capacity_check)
# calibrate_transport returns the parameters of a curve the model made itself (tests/calibration/synthetic.sh).
turgor_add_script_test(calibrate_transport_synthetic tests/calibration/synthetic.sh calibrate_transport)

# Real readers accept the files the programs write (tests/io/readers.sh,
# scripts/check_outputs.py): the .xyz with ASE (python3-ase, scripts/install-deps.sh), the
# .vtp/.pvd with VTK's XML reader (python3-vtk9: heavy, not installed by install-deps.sh). Each
# is skipped, saying why, when its Python module is missing.
if(TURGOR_BUILD_TESTS)
  foreach(reader IN ITEMS ase vtk)
    add_test(NAME outputs_read_by_${reader}
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/io/readers.sh $<TARGET_FILE:case_hardening_study>
        $<TARGET_FILE:single_cell> ${CMAKE_CURRENT_BINARY_DIR}/outputs_${reader}_scratch ${reader})
    set_tests_properties(outputs_read_by_${reader} PROPERTIES LABELS "physics" TIMEOUT 300
      SKIP_RETURN_CODE 77 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endforeach()
endif()

# Short narrated examples, numbered in reading order (examples/tutorial/): a kernel, one cell
# relaxed, one cell dried, a tissue, a custom term.
add_subdirectory(tutorial)
