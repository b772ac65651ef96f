# The Simbody simulator (scene → MultibodySystem, gripper, grasp, trajectories, recording).
# Other code sees common/search/simulator.h; only contact_meshes.h shows Simbody, to its tests.
add_library(sda_worker_simbody contact_meshes.cc point_contact.cc simbody_simulator.cc simbody_world.cc)
add_library(sda::worker_simbody ALIAS sda_worker_simbody)
target_link_libraries(sda_worker_simbody
  PUBLIC sda::worker_simulation
  PRIVATE sda::options SimTKsimbody SimTKmath SimTKcommon)
# Debian's Simbody 3.7 is built without NDEBUG, and State's inline internals change layout with
# it (StateImpl.h: debug-only members of CacheEntryInfo). point_contact.cc instantiates them
# (auto-update discrete variables), and one instantiation serves the whole process, so it is
# compiled as the library was: with NDEBUG, every Simbody test crashed in realizeTopology.
set_source_files_properties(point_contact.cc PROPERTIES COMPILE_OPTIONS -UNDEBUG)
