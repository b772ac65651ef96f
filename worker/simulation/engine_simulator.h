// The simulator over any physics engine: one manipulation (paper Alg. 2) or one settling per
// call, each in a world of its own, so calls may run in parallel threads and are bit-for-bit
// repeatable. Grasp candidates, the fallback when an approach is blocked, the stop conditions
// and the costs are the same for every engine; only the world (physics_world.h) differs.
#pragma once

#include <memory>
#include <mutex>

#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class Depenetrator;

class EngineSimulator : public Simulator {
 public:
  // `scene` is borrowed and must outlive the simulator.
  EngineSimulator(const Scene& scene, SimulationSettings settings, std::unique_ptr<PhysicsEngine> engine);
  ~EngineSimulator() override;
  EngineSimulator(const EngineSimulator&) = delete;
  EngineSimulator& operator=(const EngineSimulator&) = delete;

  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override;

  const SimulationSettings& settings() const { return settings_; }
  EngineKind engine() const { return engine_->kind(); }

 private:
  Outcome simulate_unguarded(const Job& job) const;
  struct Generators;
  const Scene* scene_;
  SimulationSettings settings_;
  std::unique_ptr<PhysicsEngine> engine_;
  std::unique_ptr<Generators> generators_;  // one swept-volume generator per scene object
  // Pushes a perception's overlaps apart before it settles; made at the first settle (a meshed
  // environment's triangles take a while), once, whichever thread gets there first.
  mutable std::once_flag depenetrator_made_;
  mutable std::unique_ptr<Depenetrator> depenetrator_;
};

}  // namespace sda
