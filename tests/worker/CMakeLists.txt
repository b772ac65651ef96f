sda_add_test(worker_test
  SOURCES
    farm/coordinator_discovery_test.cc
    farm/live_bounds_test.cc
    farm/worker_thread_test.cc
    engines/both_engines_test.cc
    engines/physics_test.cc
    engines/physics_validation_test.cc
    engines/simulator_stack_test.cc
    simulation/grasp_planner_test.cc
    simulation/gripper_path_test.cc
    simulation/simulation_settings_test.cc
  LIBS sda::worker_engines sda::worker_simbody sda::worker_farm sda::worker_synthetic
  LABELS worker)

# Simbody geometry, below the simulator's interface.
sda_add_test(contact_meshes_test
  SOURCES simbody/contact_meshes_test.cc
  LIBS sda::worker_simbody SimTKsimbody SimTKmath SimTKcommon
  LABELS worker)

# Point contact (Simbody with a contact force of our own): its points, and the textbook cases.
sda_add_test(point_contact_test
  SOURCES simbody/point_contact_test.cc
  LIBS sda::worker_simbody sda::worker_engines SimTKsimbody SimTKmath SimTKcommon
  LABELS worker)

# The Simbody world's integrator: error-controlled, or a fixed step (SimulationSettings::fixed_step).
sda_add_test(simbody_integrator_test
  SOURCES simbody/simbody_integrator_test.cc
  LIBS sda::worker_engines
  LABELS worker fast)

# The paper's scenes, planned: needs the planner as well as Simbody.
sda_add_test(paper_scenes_test
  SOURCES simbody/paper_scenes_test.cc
  LIBS sda::worker_simbody sda::coordinator_search
  LABELS worker)

# Locality over real Simbody: certified local removals against the whole configuration.
sda_add_test(locality_test
  SOURCES simulation/local_simulator_test.cc simulation/independent_piles_test.cc simulation/pile_dispatcher_test.cc
    simulation/object_boxes_test.cc
  LIBS sda::worker_simbody sda::coordinator_search
  LABELS worker simbody)

# Generated piles (sda scene generate), dropped and settled in MuJoCo, and the scene writer.
sda_add_test(pile_generator_test
  SOURCES generator/pile_generator_test.cc
  LIBS sda::worker_generator sda::worker_engines
  LABELS worker)

# MuJoCo's own loader on the document `sda scene export --mjcf` writes.
sda_add_test(mjcf_model_test
  SOURCES mujoco/mjcf_model_test.cc
  LIBS sda::worker_engines sda::worker_mujoco MuJoCo::mujoco
  LABELS worker)
