# GoogleTest suites of apps/cli (the shell tests of the programs are added in tests/CMakeLists.txt).
sda_add_test(cli_test
  SOURCES cli/plan_run_test.cc
  LIBS sda::cli
  LABELS apps simbody)
