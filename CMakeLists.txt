cmake_minimum_required(VERSION 3.18)
project(vmc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# CMAKE_BUILD_TYPE=Sanitize (scripts/sanitize.sh, CI): AddressSanitizer + UndefinedBehaviorSanitizer
# at -O1 without debug info (fast to build, still fast to run), asserts on, every UB report fatal.
set(VMC_SANITIZE_FLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
# Plain variables: project() has already created empty cache entries for the build type's flags.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 ${VMC_SANITIZE_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")

option(VMC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Headers are included by their path from the source root ("simulation/engine/simulator.hpp"):
# the same path in the build tree and, once installed, under <prefix>/include/vmc (cmake/install.cmake).
include(GNUInstallDirs)
set(VMC_INCLUDE_ROOT $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vmc>)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Boost REQUIRED COMPONENTS iostreams filesystem system)

add_compile_options(-Wall -Wextra)

# File safety: output folders (staging, safe replace, locks), checked writes, CSV. Every writer
# goes through it. The version (project(VERSION) above) is generated into vmc_version.hpp.
configure_file(cmake/vmc_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/vmc_version.hpp @ONLY)
add_library(vmc_io
  io/checked_write.cpp
  io/csv.cpp
  io/file_lock.cpp
  io/output_directory.cpp
  io/output_path.cpp
  io/toml_writer.cpp
)
target_include_directories(vmc_io PUBLIC ${VMC_INCLUDE_ROOT} $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(vmc_io PUBLIC Eigen3::Eigen)

# Linear-systems core and the chapter 6-8 realisability analysis.
add_library(vmc_analysis
  lti/polynomial.cpp
  lti/eigenvalues.cpp
  lti/on_axis_polynomials.cpp
  lti/hinf_norm.cpp
  lti/transfer_function.cpp
  lti/state_space.cpp
  lti/frequency_response.cpp
  lti/singular_values.cpp
  lti/time_response.cpp
  analysis/realisability/linear_vmc_system.cpp
  analysis/realisability/frequency_search.cpp
  analysis/realisability/prepared_problem.cpp
  analysis/realisability/small_gain.cpp
  analysis/realisability/spreads.cpp
  analysis/realisability/passivity.cpp
  analysis/realisability/closed_loop.cpp
  analysis/realisability/realisability_report.cpp
  analysis/realisability/actuator_demand.cpp
  analysis/realisability/large_force_bandwidth.cpp
  analysis/realisability/implementation_spread.cpp
  analysis/realisability/parameter_limits.cpp
  analysis/loci/parameter_locus.cpp
  models/actuators/actuator.cpp
  models/actuators/actuator_bandwidth.cpp
  models/linear/joint_units.cpp
  lti/state_space_to_tf.cpp
  models/linear/linear_vmc_problem.cpp
  models/linear/chapter8.cpp
)
target_include_directories(vmc_analysis PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_analysis PUBLIC Eigen3::Eigen)
# LAPACK (through LAPACKE, OpenBLAS underneath): dqds (dlasq1) for all singular values after our
# own bidiagonal reduction, measured 8x faster than Eigen's JacobiSVD and 1.2-1.5x faster than zgesdd
# on 12x12 complex matrices; zgemm for the modal frequency response; and dggevx for the zeros of the
# passivity Hamiltonian pencil, where Eigen's real QZ does not converge (README, "Performance").
# Optional: without it the build uses Eigen.
find_library(VMC_LAPACKE_LIBRARY lapacke)
find_library(VMC_OPENBLAS_LIBRARY openblas)
if(VMC_LAPACKE_LIBRARY AND VMC_OPENBLAS_LIBRARY)
  set_source_files_properties(lti/frequency_response.cpp lti/singular_values.cpp lti/eigenvalues.cpp
                              PROPERTIES COMPILE_DEFINITIONS VMC_HAVE_LAPACKE)
  target_link_libraries(vmc_analysis PUBLIC ${VMC_LAPACKE_LIBRARY} ${VMC_OPENBLAS_LIBRARY})
endif()

# Configuration: strict TOML reading and the problem description's files, turned into the plain
# model structs (so models/ stays free of file formats).
add_library(vmc_config
  config/toml_reader.cpp
  config/problem_config.cpp
  config/actuator_config.cpp
  config/linear_model_config.cpp
)
target_include_directories(vmc_config PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_config PUBLIC vmc_analysis tomlplusplus::tomlplusplus)

# The virtual model language (thesis chapters 2-3, 5, 6.1) and the mechanisms written in it.
file(GLOB VMC_MECHANISM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/mechanisms/*.cpp)
add_library(vmc_virtual_models
  virtual_models/serial_chain.cpp
  virtual_models/parallel_distribution.cpp
  virtual_models/components.cpp
  virtual_models/saturation.cpp
  virtual_models/component_torques.cpp
  ${VMC_MECHANISM_SOURCES}
)
target_include_directories(vmc_virtual_models PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_virtual_models PUBLIC vmc_analysis)

# Parameter sweeps (threads, and MPI ranks when OpenMPI is installed).
find_package(MPI COMPONENTS CXX)
add_library(vmc_sweeps
  sweeps/sweep_spec.cpp
  sweeps/analyze_job.cpp
  sweeps/latin_hypercube.cpp
  sweeps/tune_polish.cpp
  sweeps/sweep_runner.cpp
  sweeps/sweep_record.cpp
  sweeps/process_group.cpp
  sweeps/tuning.cpp
  sweeps/evaluation_job.cpp
)
target_include_directories(vmc_sweeps PUBLIC ${VMC_INCLUDE_ROOT})
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)
target_link_libraries(vmc_sweeps PUBLIC vmc_io vmc_analysis vmc_config vmc_simulation tomlplusplus::tomlplusplus CLI11::CLI11 Threads::Threads NLopt::nlopt)
if(MPI_CXX_FOUND)
  target_link_libraries(vmc_sweeps PUBLIC MPI::MPI_CXX)
  target_compile_definitions(vmc_sweeps PRIVATE VMC_WITH_MPI)
endif()

# Full nonlinear simulation (issue 4): MuJoCo for rigid-body dynamics, SUNDIALS CVODE (BDF) and
# ARKODE (one-step Runge-Kutta pairs, issue 10) for time.
# Debian's mujoco CMake config (2.2.2) lists /usr/include/libqhull_r, which libmujoco-dev does not
# pull in, so its imported target fails to generate: cmake/FindMuJoCo.cmake finds the header and
# library directly (and is installed for find_package(vmc)).
find_package(MuJoCo MODULE REQUIRED)
find_package(SUNDIALS REQUIRED)
file(GLOB_RECURSE VMC_SIMULATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/simulation/*.cpp)
add_library(vmc_simulation ${VMC_SIMULATION_SOURCES})
target_include_directories(vmc_simulation PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_simulation PUBLIC vmc_virtual_models MuJoCo::MuJoCo SUNDIALS::cvode_shared
                      SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
# MJCF robot models: where VMC_MODELS_DIR points at run time, else installed beside the running
# program (<prefix>/share/vmc/robots from <prefix>/bin), else next to the sources, else under the
# configured prefix (RobotModel's modelsDirectory()).
file(RELATIVE_PATH VMC_MODELS_DIR_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/vmc/robots)
target_compile_definitions(vmc_simulation PRIVATE VMC_DEFAULT_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models/robots"
                           VMC_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/vmc/robots"
                           VMC_MODELS_DIR_FROM_BINDIR="${VMC_MODELS_DIR_FROM_BINDIR}")

# Controller files (`vmc sim --model --controller`): TOML into the simulation's plain structs.
add_library(vmc_controller_config config/controller_config.cpp)
target_link_libraries(vmc_controller_config PUBLIC vmc_config vmc_simulation)

# Plots (gnuplot-iostream) and reports (tables, JSON, CSV).
file(GLOB VMC_OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reports/*.cpp)
add_library(vmc_output ${VMC_OUTPUT_SOURCES})
target_include_directories(vmc_output PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_output PUBLIC vmc_io vmc_analysis vmc_virtual_models vmc_sweeps vmc_simulation nlohmann_json::nlohmann_json Boost::iostreams Boost::filesystem Boost::system)

# Command-line front end.
file(GLOB VMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM VMC_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(vmc_cli_lib ${VMC_CLI_SOURCES})
target_include_directories(vmc_cli_lib PUBLIC ${VMC_INCLUDE_ROOT})
target_link_libraries(vmc_cli_lib PUBLIC vmc_output vmc_controller_config CLI11::CLI11 tomlplusplus::tomlplusplus)
add_executable(vmc cli/main.cpp)
target_link_libraries(vmc PRIVATE vmc_cli_lib)
# tcmalloc (gperftools' minimal allocator) behind the vmc program and the benchmarks: the analysis
# allocates many small vectors (polynomials, grids, companion matrices), and thread-cached
# allocation measured 11 % less CPU per chapter-8 point than glibc's malloc (README,
# "Performance of the analysis"). Optional, and not under the sanitizers, which bring their own.
find_library(VMC_TCMALLOC_LIBRARY tcmalloc_minimal)
if(VMC_TCMALLOC_LIBRARY AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  target_link_libraries(vmc PRIVATE ${VMC_TCMALLOC_LIBRARY})
endif()

# cmake --install: headers, libraries (vmc::analysis, vmc::simulation, ...), the CLI, the robots
# and the vmcConfig.cmake package for find_package(vmc).
include(cmake/install.cmake)

if(VMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VMC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
