sda_add_test(coordinator_test
  SOURCES
    planner_test.cc
    synthetic_simulator.cc
  LIBS sda::coordinator
  LABELS coordinator)

sda_add_test(coordinator_simbody_test
  SOURCES planner_simbody_test.cc
  LIBS sda::coordinator sda::worker
  LABELS coordinator simbody)
