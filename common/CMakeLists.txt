# The library every process links: scene model and loading, poses, costs, geometry checks.
# CGAL, assimp and yaml-cpp stay inside its .cc files.
add_library(sda_common
  convex_hull.cc
  convex_overlap.cc
  cost_kind.cc
  cost_tracker.cc
  costs.cc
  environment_overlap.cc
  job.cc
  mass_properties.cc
  mesh_file.cc
  pose.cc
  scene.cc
  scene_checks.cc
  scene_error.cc
  scene_loader.cc
  scene_summary.cc
  shape.cc
  swept_volume.cc
  triangle_mesh.cc
  yaml_reader.cc
)
add_library(sda::common ALIAS sda_common)
target_include_directories(sda_common PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(sda_common
  PUBLIC Eigen3::Eigen
  PRIVATE sda::options CGAL::CGAL assimp::assimp yaml-cpp)
