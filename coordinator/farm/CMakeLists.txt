# The coordinator's side of the farm: jobs over ZeroMQ, bounds, cache and progress over LCM, and
# the replay of a recorded farm log.
add_library(sda_coordinator_farm farm_coordinator.cc farm_watch.cc log_events.cc log_replay.cc zmq_dispatcher.cc)
add_library(sda::coordinator_farm ALIAS sda_coordinator_farm)
target_link_libraries(sda_coordinator_farm
  PUBLIC sda::coordinator_search sda::common_farm nlohmann_json::nlohmann_json
  PRIVATE sda::options sda::coordinator_report)
