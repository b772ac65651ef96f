#include "worker/engines/both_engines.h"

#include "worker/engines/engine_agreement.h"
#include "worker/mujoco/mujoco_simulator.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {

BothEnginesSimulator::BothEnginesSimulator(const Scene& scene, SimulationSettings settings, double threshold)
    : simbody_(scene, settings, simbody_engine()), mujoco_(scene, settings, mujoco_engine()), threshold_(threshold) {}

BothOutcomes BothEnginesSimulator::simulate_each(const Job& job) const {
  BothOutcomes both;
  Job each = job;
  each.engine = EngineKind::simbody;
  both.simbody = simbody_.simulate(each);
  each.engine = EngineKind::mujoco;
  both.mujoco = mujoco_.simulate(each);
  both.disagreement =
      disagreement({EngineKind::simbody, &both.simbody}, {EngineKind::mujoco, &both.mujoco}, job.cost, threshold_);
  return both;
}

Outcome BothEnginesSimulator::simulate(const Job& job) const {
  BothOutcomes both = simulate_each(job);
  Outcome &s = both.simbody, &m = both.mujoco;
  const std::string& differ = both.disagreement;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++simulations_;
    if (!differ.empty()) {
      ++disagreements_;
      if (kept_.size() < kMaxKept) kept_.push_back({job.configuration.objects, job.active, differ});
    }
  }
  // The worse: a failure over any cost, else the larger cost; Simbody's on a tie. Both ran the
  // whole job, so the stats are their sum.
  const bool mujoco_worse = m.cost(job.cost) > s.cost(job.cost);
  Outcome& worse = mujoco_worse ? m : s;
  const Outcome& other = mujoco_worse ? s : m;
  worse.stats.wall_time += other.stats.wall_time;
  worse.stats.steps += other.stats.steps;
  worse.engine_disagreement = differ;
  return std::move(worse);
}

std::int64_t BothEnginesSimulator::simulations() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return simulations_;
}

std::int64_t BothEnginesSimulator::disagreements() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return disagreements_;
}

std::vector<EngineDisagreement> BothEnginesSimulator::kept_disagreements() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return kept_;
}

}  // namespace sda
