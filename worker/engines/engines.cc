#include "worker/engines/engines.h"

#include "common/search/perceived_configuration.h"
#include "worker/mujoco/mjcf_model.h"
#include "worker/mujoco/mujoco_simulator.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {

std::unique_ptr<PhysicsEngine> make_engine(EngineKind engine) {
  return engine == EngineKind::mujoco ? mujoco_engine() : simbody_engine();
}

std::unique_ptr<EngineSimulator> make_simulator(EngineKind engine, const Scene& scene, SimulationSettings settings) {
  return std::make_unique<EngineSimulator>(scene, settings, make_engine(engine));
}

std::string mujoco_document(const Scene& scene) {
  return mjcf_model(scene, perceived_configuration(scene), SimulationSettings{}, nullptr, -1);
}

}  // namespace sda
