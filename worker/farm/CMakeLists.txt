# sda-worker's loop: discover coordinators, take jobs over ZeroMQ, apply live bounds from LCM.
# Any Simulator, through a factory.
add_library(sda_worker_farm coordinator_discovery.cc farm_worker.cc live_bounds.cc worker_process.cc worker_thread.cc)
add_library(sda::worker_farm ALIAS sda_worker_farm)
target_link_libraries(sda_worker_farm PUBLIC sda::common_farm PRIVATE sda::options)
