# FindMuJoCo: MuJoCo's header and library as the imported target MuJoCo::MuJoCo.
#
# Why a find module: Debian's mujoco CMake config (libmujoco-dev 2.2.2) lists
# /usr/include/libqhull_r among its include directories, which libmujoco-dev does not pull in, so
# its imported target mujoco::mujoco fails to generate. This module finds the header and the
# library directly. vmc uses it when it builds, and installs it beside vmcConfig.cmake so that
# find_package(vmc) finds MuJoCo the same way.
#
# Sets MUJOCO_INCLUDE_DIR, MUJOCO_LIBRARY (cache), MuJoCo_FOUND and the target MuJoCo::MuJoCo.
# Hints: MUJOCO_ROOT or CMAKE_PREFIX_PATH pointing at a MuJoCo install prefix.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h HINTS ${MUJOCO_ROOT} ENV MUJOCO_ROOT PATH_SUFFIXES include)
find_library(MUJOCO_LIBRARY mujoco HINTS ${MUJOCO_ROOT} ENV MUJOCO_ROOT PATH_SUFFIXES lib lib64)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo REQUIRED_VARS MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR)

if(MuJoCo_FOUND AND NOT TARGET MuJoCo::MuJoCo)
  add_library(MuJoCo::MuJoCo UNKNOWN IMPORTED)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()
mark_as_advanced(MUJOCO_INCLUDE_DIR MUJOCO_LIBRARY)
