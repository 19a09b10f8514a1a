find_package(CLI11 REQUIRED)

add_executable(single_cell single_cell/main.cpp)
target_link_libraries(single_cell PRIVATE turgor::turgor CLI11::CLI11)
turgor_set_warnings(single_cell)
target_compile_definitions(single_cell PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(case_hardening_study case_hardening_study/main.cpp)
target_link_libraries(case_hardening_study PRIVATE turgor::turgor CLI11::CLI11)
turgor_set_warnings(case_hardening_study)
target_compile_definitions(case_hardening_study PRIVATE TURGOR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
