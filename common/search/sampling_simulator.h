// Robust planning (issue 6): a Simulator that runs a job K times — the configuration as given,
// then K − 1 copies with every pose perturbed and then settled — and reports the statistic of the samples' costs
// as the job's outcome. The planner sees one outcome per node, so its bound and its cache work
// on the statistic unchanged: the k − 1 bound holds because every sample's volume cost is ≥ 1,
// and so is their mean or any quantile.
//
// A perturbed copy that does not come to rest is a perception that cannot be, not a failed step:
// it is left out, and the statistic is over the other samples.
// The child configuration (and any trajectories) are the first successful sample's, normally
// the unperturbed one. Budgets stay sound: for the mean a sample may stop once its cost passes
// K · budget (then the mean is above the budget); a quantile runs every sample to the end.
#pragma once

#include <memory>

#include "common/search/simulator.h"

namespace sda {

class SamplingSimulator final : public Simulator {
 public:
  // `inner` is borrowed and must outlive this.
  explicit SamplingSimulator(const Simulator& inner) : inner_(&inner) {}
  // Owns `inner` (a worker process's simulator).
  explicit SamplingSimulator(std::unique_ptr<Simulator> inner) : owned_(std::move(inner)), inner_(owned_.get()) {}

  // Jobs with sampling.samples ≤ 1 go straight to the inner simulator.
  Outcome simulate(const Job& job) const override;
  Outcome settle(const Configuration& configuration) const override { return inner_->settle(configuration); }

 private:
  std::unique_ptr<Simulator> owned_;
  const Simulator* inner_;
};

}  // namespace sda
