# GoogleTest suites of apps/cli (the shell tests of the programs are added in tests/CMakeLists.txt).
sda_add_test(cli_test
  SOURCES cli/plan_piles_test.cc cli/plan_run_test.cc
  LIBS sda::cli
  LABELS apps simbody)

# Which endpoints and LCM URLs no other host reaches. No network.
sda_add_test(loopback_test
  SOURCES cli/loopback_test.cc
  LIBS sda::cli_loopback
  LABELS apps fast)

# The one command shape: parsing, --help, usage errors and exit codes. No physics.
sda_add_test(command_test
  SOURCES cli/command_test.cc
  LIBS sda::cli_command
  LABELS apps fast)

# sda serve's core on real MuJoCo: answers, warm reuse, error replies, the scene cap. No network.
sda_add_test(plan_service_test
  SOURCES cli/plan_service_test.cc
  LIBS sda::cli_service
  LABELS apps service)
