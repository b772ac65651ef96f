// The Simbody engine (the default and the reference), and the simulator over it.
#pragma once

#include <memory>

#include "common/scene/scene.h"
#include "worker/simulation/engine_simulator.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

std::unique_ptr<PhysicsEngine> simbody_engine();

class SimbodySimulator final : public EngineSimulator {
 public:
  // `scene` is borrowed and must outlive the simulator.
  explicit SimbodySimulator(const Scene& scene, SimulationSettings settings = {})
      : EngineSimulator(scene, settings, simbody_engine()) {}
};

}  // namespace sda
