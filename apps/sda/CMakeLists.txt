# `sda`, the user's tool: one thin main dispatching to one file per command.
add_executable(sda
  benchmark_command.cc
  compare_engines_command.cc
  execute_command.cc
  experiment_command.cc
  farm_command.cc
  farm_status_command.cc
  main.cc
  plan_command.cc
  predict_command.cc
  replay_command.cc
  request_command.cc
  scene_command.cc
  scene_export_command.cc
  scene_import_command.cc
  scene_generate_command.cc
  serve_command.cc
  tree_command.cc
  view_command.cc
)
target_link_libraries(sda PRIVATE sda::options sda::cli sda::cli_service sda::coordinator_farm sda::coordinator_report sda::coordinator_policy sda::coordinator_execute sda::worker_engines sda::worker_generator sda::common_scene_import Boost::program_options)
