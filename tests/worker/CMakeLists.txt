sda_add_test(worker_test
  SOURCES
    gripper_path_test.cc
    simbody_simulator_test.cc
  LIBS sda::worker
  LABELS worker)
