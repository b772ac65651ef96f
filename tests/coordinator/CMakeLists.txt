sda_add_test(coordinator_test
  SOURCES
    planner_test.cc
    synthetic_simulator.cc
  LIBS sda::coordinator
  LABELS coordinator)
