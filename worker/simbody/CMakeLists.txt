# The Simbody simulator (scene → MultibodySystem, gripper, grasp, trajectories, recording).
# Other code sees common/search/simulator.h; only contact_meshes.h shows Simbody, to its tests.
add_library(sda_worker_simbody contact_meshes.cc simbody_simulator.cc simbody_world.cc)
add_library(sda::worker_simbody ALIAS sda_worker_simbody)
target_link_libraries(sda_worker_simbody
  PUBLIC sda::worker_simulation
  PRIVATE sda::options SimTKsimbody SimTKmath SimTKcommon)
