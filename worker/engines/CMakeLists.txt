# A simulator by engine name: the one place that links every engine.
add_library(sda_worker_engines engines.cc)
add_library(sda::worker_engines ALIAS sda_worker_engines)
target_link_libraries(sda_worker_engines
  PUBLIC sda::worker_simulation
  PRIVATE sda::worker_simbody sda::worker_mujoco sda::options)
