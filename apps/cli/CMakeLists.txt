# Command-line pieces shared by the programs.
# Where a farm process can be reached from: small, so that sda-worker needs nothing else of sda_cli.
add_library(sda_cli_loopback loopback.cc)
add_library(sda::cli_loopback ALIAS sda_cli_loopback)
target_include_directories(sda_cli_loopback PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sda_cli_loopback PRIVATE sda::options)

# One way to write a command (command.h): parsing, --help, usage errors and exit codes; small,
# so that sda-worker links it and nothing else of sda_cli.
add_library(sda_cli_command command.cc scene_arguments.cc)
add_library(sda::cli_command ALIAS sda_cli_command)
target_include_directories(sda_cli_command PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sda_cli_command PUBLIC sda::common_scene Boost::program_options PRIVATE sda::options)

add_library(sda_cli generated_pile_file.cc plan_piles.cc plan_run.cc planner_flags.cc policy_plan.cc removal_prediction.cc
                    simulator_farm.cc)
add_library(sda::cli ALIAS sda_cli)
target_link_libraries(sda_cli PUBLIC sda::cli_command sda::cli_loopback sda::coordinator_report sda::coordinator_policy
                      sda::worker_engines sda::worker_generator Boost::program_options
                      PRIVATE sda::options)

# The planning service (sda serve) and its client (sda request, sda execute --service, Python).
add_library(sda_cli_service plan_service.cc service_client.cc)
add_library(sda::cli_service ALIAS sda_cli_service)
target_link_libraries(sda_cli_service PUBLIC sda::cli sda::common_farm sda::coordinator_policy PRIVATE sda::options nlohmann_json::nlohmann_json)
