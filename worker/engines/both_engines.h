// `sda plan --engine both`: every removal simulated in Simbody and in MuJoCo from the same
// configuration, and the worse of the two taken as the node's cost, so that a careful robot
// avoids what either engine says would disturb the pile. Removals on which the engines disagree
// (engine_agreement.h) are kept for the report. Settling is Simbody's, the reference.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/simulation/engine_simulator.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

// One job on both engines: each outcome, and both verdicts where they disagree ("" otherwise).
struct BothOutcomes {
  Outcome simbody, mujoco;
  std::string disagreement;
};

struct EngineDisagreement {
  std::vector<int> objects;  // the configuration's objects (Scene indices)
  int active = -1;
  std::string verdicts;  // both engines' verdicts
};

class BothEnginesSimulator final : public Simulator {
 public:
  // `scene` is borrowed. `threshold`: significant movement under the plan's cost kind.
  BothEnginesSimulator(const Scene& scene, SimulationSettings settings, double threshold);

  // The worse of the two, with engine_disagreement set; counts and keeps the disagreements.
  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override { return simbody_.settle(configuration); }
  // Both outcomes side by side (sda compare-engines); counts nothing.
  BothOutcomes simulate_each(const Job& job) const;

  std::int64_t simulations() const;
  // At most kMaxKept, in the order met; disagreements() counts them all.
  std::vector<EngineDisagreement> kept_disagreements() const;
  std::int64_t disagreements() const;
  static constexpr std::size_t kMaxKept = 1000;

 private:
  EngineSimulator simbody_, mujoco_;
  double threshold_;
  mutable std::mutex mutex_;
  mutable std::vector<EngineDisagreement> kept_;
  mutable std::int64_t simulations_ = 0, disagreements_ = 0;
};

}  // namespace sda
