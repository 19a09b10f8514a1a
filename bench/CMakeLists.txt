find_package(benchmark REQUIRED)

add_executable(turgor_bench cell_step.cpp tissue_step.cpp fluid_block.cpp kernels.cpp neighbors.cpp guards.cpp)
target_link_libraries(turgor_bench PRIVATE turgor::turgor benchmark::benchmark_main)
turgor_set_warnings(turgor_bench)
