# ctest VmcInstall.CmakeConsumer (label "install"), run as `cmake -P` with
#   VMC_BUILD_DIR      the built tree to install (ctest runs after the build)
#   VMC_SOURCE_DIR     vmc's sources (for examples/cmake-consumer)
#   WORK_DIR           scratch folder of this test (emptied first)
#   CMAKE_INSTALL_BINDIR, _LIBDIR, _INCLUDEDIR, _DATADIR   the build's GNUInstallDirs
#   CONSUMER_CXX       the compiler vmc was built with
#   CONSUMER_BUILD_TYPE, CONSUMER_CXX_FLAGS, CONSUMER_LINKER_FLAGS  vmc's build type and flags,
#                      a sanitizer build's included (Eigen must allocate alike on both sides)
# Installs vmc into WORK_DIR/prefix, checks the installed layout, `vmc --version` and the installed
# CLI on the installed data, then configures, builds and runs the out-of-tree example against that
# prefix alone; the example checks its own physics and prints PASS.

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${VMC_BUILD_DIR}" --prefix "${prefix}")

foreach(file ${CMAKE_INSTALL_BINDIR}/vmc
             ${CMAKE_INSTALL_LIBDIR}/cmake/vmc/vmcConfig.cmake
             ${CMAKE_INSTALL_LIBDIR}/cmake/vmc/vmcConfigVersion.cmake
             ${CMAKE_INSTALL_LIBDIR}/cmake/vmc/vmcTargets.cmake
             ${CMAKE_INSTALL_LIBDIR}/cmake/vmc/FindMuJoCo.cmake
             ${CMAKE_INSTALL_INCLUDEDIR}/vmc/vmc_version.hpp
             ${CMAKE_INSTALL_INCLUDEDIR}/vmc/simulation/controllers/controller.hpp
             ${CMAKE_INSTALL_INCLUDEDIR}/vmc/analysis/realisability/small_gain.hpp
             ${CMAKE_INSTALL_DATADIR}/vmc/robots/spring_turkey.xml
             ${CMAKE_INSTALL_DATADIR}/doc/vmc/LICENSE)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
file(GLOB_RECURSE stray_sources RELATIVE "${prefix}" "${prefix}/${CMAKE_INSTALL_INCLUDEDIR}/*.cpp")
if(stray_sources)
  message(FATAL_ERROR "sources installed with the headers: ${stray_sources}")
endif()

run_step("installed vmc --version" "${prefix}/${CMAKE_INSTALL_BINDIR}/vmc" --version)
if(NOT step_output MATCHES "^vmc [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "installed vmc --version printed '${step_output}'")
endif()
message(STATUS "installed: ${step_output}")

# The installed CLI on the installed data alone: an example MIMO problem config, and a short
# knee-bends run, whose robot the installed vmc reads from the robots installed beside it (not the
# source tree's). Exit 1 only says a criterion of the shortened run failed; the run must complete.
set(installed_vmc "${prefix}/${CMAKE_INSTALL_BINDIR}/vmc")
run_step("installed vmc analyze on the installed configs/two-joint-leg.toml"
         "${installed_vmc}" analyze --config "${prefix}/${CMAKE_INSTALL_DATADIR}/vmc/configs/two-joint-leg.toml" --json)
if(NOT step_output MATCHES "\"passivity\"")
  message(FATAL_ERROR "installed vmc analyze printed no passivity result:\n${step_output}")
endif()
function(installed_knee_bends)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=VMC_MODELS_DIR "${installed_vmc}" sim knee-bends --t-end 0.3 --json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(sim_rc ${rc} PARENT_SCOPE)
  set(sim_out "${out}" PARENT_SCOPE)
  set(sim_err "${err}" PARENT_SCOPE)
endfunction()
installed_knee_bends()
if(NOT (sim_rc EQUAL 0 OR sim_rc EQUAL 1) OR NOT sim_out MATCHES "\"complete\":true")
  message(FATAL_ERROR "installed vmc sim knee-bends (exit ${sim_rc}):\n${sim_out}\n${sim_err}")
endif()
# Which copy it read: spoil the installed one, and the installed vmc must fail naming it.
get_filename_component(real_prefix "${prefix}" REALPATH)
set(installed_robot "${real_prefix}/${CMAKE_INSTALL_DATADIR}/vmc/robots/spring_turkey.xml")
file(WRITE "${installed_robot}" "<mujoco")
installed_knee_bends()
string(FIND "${sim_err}" "${installed_robot}" named_at)
if(sim_rc EQUAL 0 OR named_at EQUAL -1)
  message(FATAL_ERROR "installed vmc did not read its installed robots (exit ${sim_rc}):\n${sim_err}")
endif()

set(build "${WORK_DIR}/consumer-build")
run_step("configuring examples/cmake-consumer"
         ${CMAKE_COMMAND} -S "${VMC_SOURCE_DIR}/examples/cmake-consumer" -B "${build}"
         "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX}"
         "-DCMAKE_BUILD_TYPE=${CONSUMER_BUILD_TYPE}" "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
         "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}")
file(READ "${build}/CMakeCache.txt" cache)
string(REGEX MATCH "vmc_DIR:PATH=[^\n]*" found_at "${cache}")
if(NOT found_at STREQUAL "vmc_DIR:PATH=${prefix}/${CMAKE_INSTALL_LIBDIR}/cmake/vmc")
  message(FATAL_ERROR "find_package(vmc) found '${found_at}', not the temporary prefix ${prefix}")
endif()
run_step("building examples/cmake-consumer" ${CMAKE_COMMAND} --build "${build}" -j 2)
run_step("running one_leg_knee_bends" "${build}/one_leg_knee_bends")
message(STATUS "one_leg_knee_bends:\n${step_output}")
if(NOT step_output MATCHES "\nPASS\n")
  message(FATAL_ERROR "one_leg_knee_bends did not print PASS")
endif()
