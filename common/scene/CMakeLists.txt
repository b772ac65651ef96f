# The scene model, its YAML and mesh loading, and its geometric checks.
add_library(sda_common_scene
  depenetration.cc
  drop_cost.cc
  environment_overlap.cc
  mass_properties.cc
  mesh_file.cc
  ply_check.cc
  scene.cc
  scene_writer.cc
  scene_checks.cc
  scene_error.cc
  scene_limits.cc
  scene_loader.cc
  scene_summary.cc
  shape.cc
  yaml_reader.cc
)
add_library(sda::common_scene ALIAS sda_common_scene)
target_link_libraries(sda_common_scene
  PUBLIC sda::common_costs sda::common_geometry
  PRIVATE sda::options assimp::assimp yaml-cpp)
