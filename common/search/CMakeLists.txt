# The seam between the search and the physics: Job and Outcome, the Simulator and JobDispatcher
# interfaces, the embedded thread pool, and robust (sampled) simulation over any Simulator.
add_library(sda_common_search
  engine_kind.cc
  events.cc
  job.cc
  perceived_configuration.cc
  plan_status.cc
  pose_sampling.cc
  sampling_simulator.cc
  seeded_random.cc
  thread_pool_dispatcher.cc
  virtual_farm_dispatcher.cc
)
add_library(sda::common_search ALIAS sda_common_search)
target_link_libraries(sda_common_search PUBLIC sda::common_scene sda::common_costs Threads::Threads PRIVATE sda::options)
