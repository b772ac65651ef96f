# The planner: tree expansion, branch-and-bound, the similarity cache, dispatch.
add_library(sda_coordinator
  experiment_results.cc
  farm_coordinator.cc
  plan_report.cc
  planner.cc
  search_statistics.cc
  similarity_cache.cc
  zmq_dispatcher.cc
)
add_library(sda::coordinator ALIAS sda_coordinator)
target_link_libraries(sda_coordinator PUBLIC sda::common Threads::Threads PRIVATE sda::options sda::wire nlohmann_json::nlohmann_json)
add_dependencies(sda_coordinator sda_build_info)  # plan_report.cc includes build_info.h
