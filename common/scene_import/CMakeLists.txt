# Scenes from SDFormat worlds (libsdformat) and URDF files (urdfdom): sda scene import.
add_library(sda_common_scene_import
  imported_body.cc
  sdf_import.cc
  urdf_import.cc
)
add_library(sda::common_scene_import ALIAS sda_common_scene_import)
target_include_directories(sda_common_scene_import SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sda_common_scene_import
  PUBLIC sda::common_scene
  PRIVATE sda::options sdformat12::sdformat12 ${urdfdom_LIBRARIES})
