#include "worker/engines/engines.h"

#include "worker/mujoco/mujoco_simulator.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {

std::unique_ptr<PhysicsEngine> make_engine(EngineKind engine) {
  return engine == EngineKind::mujoco ? mujoco_engine() : simbody_engine();
}

std::unique_ptr<EngineSimulator> make_simulator(EngineKind engine, const Scene& scene, SimulationSettings settings) {
  return std::make_unique<EngineSimulator>(scene, settings, make_engine(engine));
}

}  // namespace sda
