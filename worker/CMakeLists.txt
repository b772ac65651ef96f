# The worker: what any physics engine shares, the Simbody and MuJoCo engines, a synthetic
# stand-in, and the farm loop that serves jobs.
add_subdirectory(simulation)  # settings, gripper paths, grasp candidates, the removal loop: no engine
add_subdirectory(simbody)     # the Simbody engine; Simbody stays in this folder
add_subdirectory(mujoco)      # the MuJoCo engine; MuJoCo stays in this folder
add_subdirectory(engines)     # an engine by name, and both at once
add_subdirectory(generator)   # generated piles: realistic products dropped and settled
add_subdirectory(synthetic)   # a simulator with no physics, for search tests and farm benchmarks
add_subdirectory(farm)        # sda-worker's loop: jobs over ZeroMQ, live bounds over LCM
