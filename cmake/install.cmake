# `cmake --install build [--prefix DIR]`: vmc as a library for other people's programs (issue 13 part 4).
#
#   <prefix>/bin/vmc                       the command-line tool
#   <prefix>/include/vmc/<folder>/*.hpp    the headers, by the same paths as in the source tree
#   <prefix>/lib/libvmc_*.a                the libraries (static)
#   <prefix>/lib/cmake/vmc/                vmcConfig.cmake, its version file, the exported targets
#                                          and FindMuJoCo.cmake
#   <prefix>/share/vmc/robots/             the MJCF robots (RobotModel::load("spring_turkey"))
#   <prefix>/share/vmc/configs/            the example problem, sweep and tuning files
#   <prefix>/share/doc/vmc/                LICENSE, README.md, examples/
#
# A consumer writes find_package(vmc 0.1 REQUIRED) and links the namespaced targets below;
# examples/cmake-consumer is one, built and run by the test VmcInstall.CmakeConsumer.
include(CMakePackageConfigHelpers)

# Every library CMakeLists.txt defines (vmc_*) is exported, so a library added later cannot be left
# out of the export set (which would fail the configure step of whoever links it publicly).
# Exported name: vmc_analysis is vmc::analysis, vmc_cli_lib is vmc::cli.
get_property(top_level_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
set(VMC_EXPORTED_LIBRARIES "")
foreach(target IN LISTS top_level_targets)
  get_target_property(type ${target} TYPE)
  if(target MATCHES "^vmc_" AND type MATCHES "^(STATIC|SHARED)_LIBRARY$")
    list(APPEND VMC_EXPORTED_LIBRARIES ${target})
  endif()
endforeach()
foreach(library IN LISTS VMC_EXPORTED_LIBRARIES)
  string(REGEX REPLACE "^vmc_" "" exported_name ${library})
  string(REGEX REPLACE "_lib$" "" exported_name ${exported_name})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${exported_name})
  add_library(vmc::${exported_name} ALIAS ${library})
endforeach()
set_target_properties(vmc PROPERTIES EXPORT_NAME vmc)

install(TARGETS ${VMC_EXPORTED_LIBRARIES} vmc EXPORT vmcTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The headers of every top-level source folder (a folder added or lifted later is installed too);
# not the tests', benchmarks', examples' or build folders'.
file(GLOB top_level_entries LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(VMC_HEADER_FOLDERS "")
foreach(entry IN LISTS top_level_entries)
  file(GLOB_RECURSE headers_in_entry ${CMAKE_CURRENT_SOURCE_DIR}/${entry}/*.hpp)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${entry} AND headers_in_entry
     AND NOT entry MATCHES "^(tests|benchmarks|examples|scripts|cmake|configs|results|build.*|\\..*)$")
    list(APPEND VMC_HEADER_FOLDERS ${entry})
  endif()
endforeach()
foreach(folder IN LISTS VMC_HEADER_FOLDERS)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vmc
          FILES_MATCHING PATTERN "*.hpp" PATTERN "robots" EXCLUDE)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/vmc_version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vmc)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/models/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vmc/robots)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vmc/configs)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples PATTERN "build*" EXCLUDE)

set(VMC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vmc)
install(EXPORT vmcTargets NAMESPACE vmc:: DESTINATION ${VMC_INSTALL_CMAKEDIR})
# What the config must find again for the exported targets' links (the same find_package calls as
# CMakeLists.txt; MPI only when this build linked it).
set(VMC_CONFIG_WITH_MPI ${MPI_CXX_FOUND})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/vmcConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/vmcConfig.cmake INSTALL_DESTINATION ${VMC_INSTALL_CMAKEDIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the interfaces, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vmcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vmcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/vmcConfigVersion.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/FindMuJoCo.cmake
        DESTINATION ${VMC_INSTALL_CMAKEDIR})
