sda_add_test(coordinator_test
  SOURCES planner_test.cc
  LIBS sda::coordinator sda::worker
  LABELS coordinator)

sda_add_test(coordinator_simbody_test
  SOURCES planner_simbody_test.cc
  LIBS sda::coordinator sda::worker
  LABELS coordinator simbody)

sda_add_test(farm_test
  SOURCES farm_test.cc farm_process_test.cc log_replay_test.cc
  LIBS sda::coordinator sda::worker sda::wire
  LABELS coordinator farm)
