# Command-line pieces shared by the programs.
add_library(sda_cli plan_run.cc planner_flags.cc scene_arguments.cc)
add_library(sda::cli ALIAS sda_cli)
target_link_libraries(sda_cli PUBLIC sda::coordinator_report sda::worker_engines Boost::program_options PRIVATE sda::options)
