# A simulator by engine name, both engines at once, whether two engines agree, and the one
# simulator stack every program builds, and the textbook cases every engine is measured on: the
# one place that links every engine.
add_library(sda_worker_engines both_engines.cc engine_agreement.cc engines.cc physics_validation.cc simulator_stack.cc)
add_library(sda::worker_engines ALIAS sda_worker_engines)
target_link_libraries(sda_worker_engines
  PUBLIC sda::worker_simulation
  PRIVATE sda::worker_simbody sda::worker_mujoco sda::options)
