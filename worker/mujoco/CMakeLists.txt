# The MuJoCo simulator (scene → MJCF → mjModel, a mocap paddle, the carried object prescribed). Other code sees
# common/search/simulator.h and worker/simulation/engine_simulator.h; MuJoCo stays in this folder.
add_library(sda_worker_mujoco mjcf_model.cc mujoco_simulator.cc mujoco_world.cc)
add_library(sda::worker_mujoco ALIAS sda_worker_mujoco)
target_link_libraries(sda_worker_mujoco
  PUBLIC sda::worker_simulation
  PRIVATE sda::options MuJoCo::mujoco)
