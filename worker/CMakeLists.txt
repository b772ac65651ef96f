# The worker: what any physics engine shares, the Simbody engine, a synthetic stand-in, and the
# farm loop that serves jobs.
add_subdirectory(simulation)  # settings, gripper paths, grasp candidates: pure geometry
add_subdirectory(simbody)     # the Simbody simulator; Simbody stays in this folder
add_subdirectory(synthetic)   # a simulator with no physics, for search tests and farm benchmarks
add_subdirectory(farm)        # sda-worker's loop: jobs over ZeroMQ, live bounds over LCM
