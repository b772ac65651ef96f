sda_add_test(worker_test
  SOURCES
    gripper_path_test.cc
    live_bounds_test.cc
    simbody_simulator_test.cc
  LIBS sda::worker
  LABELS worker)

# Simbody geometry, below the simulator's interface.
sda_add_test(contact_meshes_test
  SOURCES contact_meshes_test.cc
  LIBS sda::worker SimTKsimbody SimTKmath SimTKcommon
  LABELS worker)

# The paper's scenes, planned: needs the planner as well as Simbody.
sda_add_test(paper_scenes_test
  SOURCES paper_scenes_test.cc
  LIBS sda::worker sda::coordinator
  LABELS worker)
