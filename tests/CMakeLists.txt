find_package(GTest REQUIRED)
include(GoogleTest)

# One folder of tests per part of the library; each folder's files are compiled into vmc_tests.
file(GLOB VMC_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/lti/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/realisability/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loci/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reports/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/virtual_models/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mechanisms/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/config/*.cpp
)
add_executable(vmc_tests ${VMC_TEST_SOURCES})
target_link_libraries(vmc_tests PRIVATE vmc_cli_lib GTest::gtest_main)
target_compile_definitions(vmc_tests PRIVATE VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(vmc_tests DISCOVERY_TIMEOUT 60)

# End-to-end tests of the vmc binary: exit codes, JSON contract, output folders.
add_executable(vmc_cli_tests cli/cli_test.cpp)
target_link_libraries(vmc_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_cli_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>"
                                                  VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_cli_tests vmc)
gtest_discover_tests(vmc_cli_tests DISCOVERY_TIMEOUT 60)

# Issue 13 part 1: the analysis in the user's terms (verdict, --require, kv/bv, ranges, aliases, per joint).
add_executable(vmc_problem_cli_tests cli/problem_cli_test.cpp)
target_link_libraries(vmc_problem_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_problem_cli_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_problem_cli_tests vmc)
gtest_discover_tests(vmc_problem_cli_tests DISCOVERY_TIMEOUT 60)

# Issue 13 part 3: every examples/<name>/ with robot.xml and controller.toml runs and passes its criteria.
file(GLOB VMC_SIM_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*/controller.toml)
foreach(controller ${VMC_SIM_EXAMPLES})
  get_filename_component(example_dir ${controller} DIRECTORY)
  get_filename_component(example ${example_dir} NAME)
  add_test(NAME example_sim_${example} COMMAND vmc sim --model ${example_dir}/robot.xml --controller ${controller})
  set_tests_properties(example_sim_${example} PROPERTIES TIMEOUT 120)
endforeach()

# vmc linearize (issue 13 part 2) and vmc validate (issue 12 part 3) end to end.
add_executable(vmc_linearize_cli_tests cli/linearize_cli_test.cpp)
target_link_libraries(vmc_linearize_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_linearize_cli_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_linearize_cli_tests vmc)
gtest_discover_tests(vmc_linearize_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(vmc_sim_cli_tests cli/sim_cli_test.cpp)
target_link_libraries(vmc_sim_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_sim_cli_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_sim_cli_tests vmc)
gtest_discover_tests(vmc_sim_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Issue 9, file safety end to end: --out rules, safe replace, resume records, checked writes, locks.
add_executable(vmc_file_safety_tests cli/file_safety_test.cpp)
target_link_libraries(vmc_file_safety_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_file_safety_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                         VMC_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(vmc_file_safety_tests vmc)
gtest_discover_tests(vmc_file_safety_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

find_program(VMC_MPIRUN_EXECUTABLE mpirun)
if(NOT VMC_MPIRUN_EXECUTABLE)
  set(VMC_MPIRUN_EXECUTABLE "")
endif()
add_executable(vmc_sweep_cli_tests cli/sweep_cli_test.cpp)
target_link_libraries(vmc_sweep_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(vmc_sweep_cli_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>"
                                                        VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                        VMC_MPIRUN="${VMC_MPIRUN_EXECUTABLE}")
add_dependencies(vmc_sweep_cli_tests vmc)
gtest_discover_tests(vmc_sweep_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The HTML report opened in headless Chromium (Debian's chromium, installed by scripts/install-deps.sh).
find_program(VMC_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(NOT VMC_CHROMIUM_EXECUTABLE)
  set(VMC_CHROMIUM_EXECUTABLE "")
endif()
add_executable(vmc_report_browser_tests report_browser/report_browser_test.cpp)
target_link_libraries(vmc_report_browser_tests PRIVATE GTest::gtest_main)
target_compile_definitions(vmc_report_browser_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                             VMC_CHROMIUM="${VMC_CHROMIUM_EXECUTABLE}"
                                                             VMC_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(vmc_report_browser_tests vmc)
gtest_discover_tests(vmc_report_browser_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Issue 9's input cases: exit 2, one line, the user's names, the documented limits and ranges.
add_executable(vmc_input_tests cli/input_validation_test.cpp)
target_link_libraries(vmc_input_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_input_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_input_tests vmc)
gtest_discover_tests(vmc_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# A deterministic fuzz test of the vmc binary (seeded from tests/fuzz/corpus; VMC_FUZZ_SEED replays).
add_executable(vmc_fuzz_tests fuzz/fuzz_test.cpp)
target_link_libraries(vmc_fuzz_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vmc_fuzz_tests PRIVATE VMC_BINARY="$<TARGET_FILE:vmc>" VMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vmc_fuzz_tests vmc)
gtest_discover_tests(vmc_fuzz_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)

# Acceptance runs of the quadruped trot (issue 11): the paper's three experiments and the searches,
# minutes of simulation, hence their own executable and a generous timeout.
add_executable(vmc_quadruped_acceptance_tests acceptance/quadruped_trot_acceptance_test.cpp)
target_link_libraries(vmc_quadruped_acceptance_tests PRIVATE vmc_cli_lib GTest::gtest_main)
gtest_discover_tests(vmc_quadruped_acceptance_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 3600 LABELS acceptance)

# Issue 13 part 4, vmc as a library: installs this build into a temporary prefix, checks the layout
# and the installed `vmc --version`, then configures, builds and runs examples/cmake-consumer against
# that prefix (tests/install/cmake_consumer_test.cmake). Label "install"; about a minute on 2 cores.
# The example gets this build's flags (Eigen's layout and allocator must match on both sides, README).
set(VMC_CONSUMER_CXX_FLAGS "${CMAKE_CXX_FLAGS}")
set(VMC_CONSUMER_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS}")
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  string(APPEND VMC_CONSUMER_CXX_FLAGS " ${CMAKE_CXX_FLAGS_SANITIZE}")
  string(APPEND VMC_CONSUMER_LINKER_FLAGS " ${CMAKE_EXE_LINKER_FLAGS_SANITIZE}")
endif()
add_test(NAME VmcInstall.CmakeConsumer
         COMMAND ${CMAKE_COMMAND} -DVMC_BUILD_DIR=${CMAKE_BINARY_DIR} -DVMC_SOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_consumer -DCONSUMER_CXX=${CMAKE_CXX_COMPILER}
                 -DCMAKE_INSTALL_BINDIR=${CMAKE_INSTALL_BINDIR} -DCMAKE_INSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DCMAKE_INSTALL_INCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DCMAKE_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR}
                 -DCONSUMER_BUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCONSUMER_CXX_FLAGS=${VMC_CONSUMER_CXX_FLAGS}"
                 "-DCONSUMER_LINKER_FLAGS=${VMC_CONSUMER_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/cmake_consumer_test.cmake)
set_tests_properties(VmcInstall.CmakeConsumer PROPERTIES LABELS install TIMEOUT 300)
