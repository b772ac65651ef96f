#include "worker/simbody/simbody_simulator.h"

#include "worker/simbody/simbody_world.h"

namespace sda {
namespace {

class SimbodyEngine final : public PhysicsEngine {
 public:
  EngineKind kind() const override { return EngineKind::simbody; }
  std::unique_ptr<PhysicsWorld> world(const Scene& scene, const Configuration& configuration,
                                      const SimulationSettings& settings, const GraspPlan* grasp,
                                      int active) const override {
    return std::make_unique<SimbodyWorld>(scene, configuration, settings, grasp, active);
  }
};

}  // namespace

std::unique_ptr<PhysicsEngine> simbody_engine() { return std::make_unique<SimbodyEngine>(); }

}  // namespace sda
