find_package(benchmark REQUIRED)
file(GLOB VMC_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vmc_benchmarks ${VMC_BENCHMARK_SOURCES})
target_link_libraries(vmc_benchmarks PRIVATE vmc_analysis vmc_virtual_models vmc_output benchmark::benchmark_main)
