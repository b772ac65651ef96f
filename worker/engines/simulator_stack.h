// The one simulator every program builds: the engine the flags choose (or both, each job on
// Simbody and on MuJoCo, the worse verdict kept), locality for the jobs that ask for it
// (Job::local), and robust sampling for the jobs that carry it (Job::sampling). `sda plan`,
// `sda execute`, `sda benchmark`, `sda experiment`, `sda-coordinator` (to settle) and `sda-worker`
// all build this one; independent piles wrap it (worker/simulation/independent_piles.h).
#pragma once

#include <memory>

#include "common/scene/scene.h"
#include "common/search/engine_kind.h"
#include "common/search/simulator.h"
#include "worker/simulation/local_simulator.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class BothEnginesSimulator;
class EngineSimulator;

class SimulatorStack final : public Simulator {
 public:
  // `scene` is borrowed. `both_threshold`: with both engines, the cost difference counted as a
  // disagreement (the plan's significant movement).
  SimulatorStack(const Scene& scene, EngineChoice engine, double both_threshold = 0, SimulationSettings settings = {});
  ~SimulatorStack() override;
  SimulatorStack(const SimulatorStack&) = delete;
  SimulatorStack& operator=(const SimulatorStack&) = delete;

  // Sampling, then locality when the job asks, then the engine or both.
  Outcome simulate(const Job& job) const override;
  // The engine's (Simbody's with both: the reference).
  Outcome settle(const Configuration& configuration) const override;

  // The chosen engine alone (Simbody with both), no locality, no sampling: the world a closed
  // loop executes in.
  const Simulator& reference() const;
  EngineChoice engine() const { return engine_; }
  const SimulationSettings& settings() const;
  // With both engines, what they disagreed on; else null.
  const BothEnginesSimulator* both() const { return both_.get(); }
  LocalSimulator::Counters locality() const { return local_->counters(); }

 private:
  EngineChoice engine_;
  std::unique_ptr<EngineSimulator> engine_simulator_;  // the chosen engine; Simbody with both
  std::unique_ptr<BothEnginesSimulator> both_;
  std::unique_ptr<LocalSimulator> local_;  // around both or the engine
  std::unique_ptr<Simulator> sampling_;    // around locality when asked: the top
};

}  // namespace sda
