#include "worker/mujoco/mujoco_simulator.h"

#include "worker/mujoco/mujoco_world.h"

namespace sda {
namespace {

class MujocoEngine final : public PhysicsEngine {
 public:
  EngineKind kind() const override { return EngineKind::mujoco; }
  std::unique_ptr<PhysicsWorld> world(const Scene& scene, const Configuration& configuration,
                                      const SimulationSettings& settings, const GraspPlan* grasp,
                                      int active) const override {
    return std::make_unique<MujocoWorld>(scene, configuration, settings, grasp, active);
  }
};

}  // namespace

std::unique_ptr<PhysicsEngine> mujoco_engine() { return std::make_unique<MujocoEngine>(); }

}  // namespace sda
