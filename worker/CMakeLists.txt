# The Simbody simulator (scene → MultibodySystem, gripper, grasp, trajectories, recording).
# Simbody stays inside this folder: other code sees common/simulator.h.
add_library(sda_worker
  contact_meshes.cc
  farm_worker.cc
  live_bounds.cc
  grasp_planner.cc
  gripper_path.cc
  simbody_simulator.cc
  simbody_world.cc
  simulation_settings.cc
  synthetic_simulator.cc
  worker_process.cc
)
add_library(sda::worker ALIAS sda_worker)
target_link_libraries(sda_worker
  PUBLIC sda::common
  PRIVATE sda::options sda::wire SimTKsimbody SimTKmath SimTKcommon)
