# What a physics engine needs beyond the scene: numerical settings, gripper trajectories, grasp
# candidates checked against the static environment, and locality (simulating only what a
# removal can reach) over any engine. Pure geometry, no engine.
add_library(sda_worker_simulation engine_simulator.cc grasp_planner.cc gripper_path.cc independent_piles.cc local_simulator.cc object_boxes.cc pile_dispatcher.cc
                               simulation_settings.cc)
add_library(sda::worker_simulation ALIAS sda_worker_simulation)
target_link_libraries(sda_worker_simulation PUBLIC sda::common_search PRIVATE sda::common_costs sda::options)
