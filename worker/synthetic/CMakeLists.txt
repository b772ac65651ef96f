# A synthetic simulator: costs from a formula after an optional delay, no physics. For tests of
# the search and for benchmarks of the farm (`sda-worker --synthetic`).
add_library(sda_worker_synthetic synthetic_simulator.cc)
add_library(sda::worker_synthetic ALIAS sda_worker_synthetic)
target_link_libraries(sda_worker_synthetic PUBLIC sda::common_search PRIVATE sda::options)
