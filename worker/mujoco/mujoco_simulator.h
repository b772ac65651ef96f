// The MuJoCo engine, and the simulator over it (docs/simulation.md#mujoco).
#pragma once

#include <memory>

#include "common/scene/scene.h"
#include "worker/simulation/engine_simulator.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

std::unique_ptr<PhysicsEngine> mujoco_engine();

class MujocoSimulator final : public EngineSimulator {
 public:
  // `scene` is borrowed and must outlive the simulator.
  explicit MujocoSimulator(const Scene& scene, SimulationSettings settings = {})
      : EngineSimulator(scene, settings, mujoco_engine()) {}
};

}  // namespace sda
