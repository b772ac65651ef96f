# Code every process shares, one library per concern, each depending only on those listed before it.
# CGAL, assimp and yaml-cpp stay inside .cc files (linked PRIVATE); ZeroMQ and the generated LCM
# types only in common/farm.
add_subdirectory(util)      # whole-file I/O, std::visit helper
add_subdirectory(geometry)  # poses, triangle meshes, convex hulls and overlap
add_subdirectory(costs)     # the paper's four costs and their running tracker
add_subdirectory(scene)     # the scene model, its loader and checks
add_subdirectory(scene_import)  # scenes from SDFormat worlds and URDF files
add_subdirectory(search)    # Job, Outcome, Simulator, JobDispatcher: the seam between search and physics
add_subdirectory(farm)      # the farm's transports: wire format, LCM bus, ZeroMQ, scene bundles
