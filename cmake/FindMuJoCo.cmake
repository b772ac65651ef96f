# Finds MuJoCo as Debian 12 packages it (libmujoco-dev, 2.2.2). Its own CMake config names
# /usr/include/libqhull_r, which no dependency of the package installs, so it is not used.
# Defines the imported target MuJoCo::mujoco and MuJoCo_VERSION ("2.2.2").
find_path(MuJoCo_INCLUDE_DIR mujoco/mujoco.h)
find_library(MuJoCo_LIBRARY mujoco)
if(MuJoCo_INCLUDE_DIR)
  file(STRINGS "${MuJoCo_INCLUDE_DIR}/mujoco/mujoco.h" _mj_version REGEX "#define mjVERSION_HEADER [0-9]+")
  string(REGEX REPLACE ".* ([0-9])([0-9])([0-9]+).*" "\\1.\\2.\\3" MuJoCo_VERSION "${_mj_version}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo REQUIRED_VARS MuJoCo_LIBRARY MuJoCo_INCLUDE_DIR VERSION_VAR MuJoCo_VERSION)

if(MuJoCo_FOUND AND NOT TARGET MuJoCo::mujoco)
  add_library(MuJoCo::mujoco UNKNOWN IMPORTED)
  set_target_properties(MuJoCo::mujoco PROPERTIES
    IMPORTED_LOCATION "${MuJoCo_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MuJoCo_INCLUDE_DIR}")
endif()
