find_package(benchmark REQUIRED)
file(GLOB VMC_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vmc_benchmarks ${VMC_BENCHMARK_SOURCES})
target_link_libraries(vmc_benchmarks PRIVATE vmc_analysis vmc_virtual_models vmc_output benchmark::benchmark_main)
# The Octave peer script's location, and whether LAPACK (OpenBLAS) is linked, for the analysis rows.
target_compile_definitions(vmc_benchmarks PRIVATE VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(VMC_LAPACKE_LIBRARY AND VMC_OPENBLAS_LIBRARY)
  target_compile_definitions(vmc_benchmarks PRIVATE VMC_HAVE_LAPACKE)
endif()
