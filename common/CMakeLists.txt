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
  pose_sampling.cc
  sampling_simulator.cc
  scene.cc
  scene_bundle.cc
  scene_checks.cc
  scene_error.cc
  scene_loader.cc
  scene_summary.cc
  seeded_random.cc
  shape.cc
  swept_volume.cc
  text_file.cc
  thread_pool_dispatcher.cc
  triangle_mesh.cc
  yaml_reader.cc
)
add_library(sda::common ALIAS sda_common)
target_include_directories(sda_common PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(sda_common
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE sda::options CGAL::CGAL assimp::assimp yaml-cpp)

# The wire format of the farm: Job and Outcome to and from the LCM types, validated. A separate
# target so that only farm code sees generated types.
add_library(sda_wire lcm_bus.cc wire.cc zmq_context.cc)
add_library(sda::wire ALIAS sda_wire)
target_link_libraries(sda_wire PUBLIC sda::common sda::lcmtypes cppzmq PRIVATE sda::options)
