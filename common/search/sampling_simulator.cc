#include "common/search/sampling_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/search/pose_sampling.h"

namespace sda {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One cost field of every sample; failed samples count as infinite.
std::vector<double> field(const std::vector<Outcome>& samples, double Costs::*member) {
  std::vector<double> values;
  for (const auto& o : samples) values.push_back(has_infinite_cost(o.status) ? kInfinity : o.costs.*member);
  return values;
}

double statistic(std::vector<double> values, int planned, const SamplingSettings& s) {
  if (s.statistic == SampleStatistic::mean) {
    double sum = 0;
    for (double v : values) sum += v;  // samples not run (early stop) count as 0: a lower bound
    return sum / planned;
  }
  std::sort(values.begin(), values.end());
  const int rank = std::clamp(static_cast<int>(std::ceil(s.quantile * planned)), 1, planned);
  return values[rank - 1];
}

}  // namespace

Outcome SamplingSimulator::simulate(const Job& job) const {
  const SamplingSettings& s = job.sampling;
  if (s.samples <= 1) return inner_->simulate(job);
  const int planned = s.samples;
  const bool mean = s.statistic == SampleStatistic::mean;
  const double sample_budget = mean && std::isfinite(job.budget) ? job.budget * planned : kInfinity;

  Job sample = job;
  sample.sampling.samples = 1;
  sample.budget = sample_budget;
  std::vector<Outcome> samples;
  int left_out = 0;    // perturbed copies that would not rest
  double running = 0;  // Σ of the samples' job.cost, for the mean's early stop
  bool over_budget = false;
  for (int i = 0; i < planned; ++i) {
    if (job.abandon && job.abandon->load()) break;  // the worker is stopping: what is left is not run
    if (i > 0) {
      // A perturbed pose is a guess, not a physical state (boxes tilted into the floor): the
      // sample starts from where it comes to rest, so that settling is not counted as damage.
      // Noise can also make a perception that cannot be (a carton tilted off its support, a can
      // rolling): it says nothing of the action, so it is left out of the statistic, not
      // counted as a failed step.
      const Outcome settled = inner_->settle(perturbed_sample(job.configuration, job.active, s, i));
      if (settled.status != OutcomeStatus::ok) {
        ++left_out;
        continue;
      }
      sample.configuration = settled.child;
    }
    samples.push_back(inner_->simulate(sample));
    const Outcome& o = samples.back();
    if (!mean) continue;
    if (has_infinite_cost(o.status)) break;  // the mean is infinite whatever follows
    // Less one per fallen object: the part of a step's cost a budget bounds (CostTracker::running).
    running += o.cost(job.cost) - static_cast<double>(o.dropped.size());
    // Sound with copies left out too: the mean is then over fewer samples, so higher.
    if (o.status == OutcomeStatus::exceeds_budget || running > job.budget * planned) {
      over_budget = true;
      break;
    }
  }

  if (job.abandon && job.abandon->load()) {  // never reported: the worker that stops drops it
    Outcome out;
    out.job_id = job.id;
    out.status = OutcomeStatus::simulation_failed;
    out.message = "abandoned: stopping";
    return out;
  }
  // The child and the trajectories: the first sample that succeeded, else the first.
  auto chosen =
      std::find_if(samples.begin(), samples.end(), [](const Outcome& o) { return o.status == OutcomeStatus::ok; });
  Outcome out = chosen != samples.end() ? *chosen : samples.front();
  out.job_id = job.id;
  out.stats = {};
  for (const auto& o : samples) {
    out.stats.simulated_time += o.stats.simulated_time;
    out.stats.wall_time += o.stats.wall_time;
    out.stats.steps += o.stats.steps;
  }
  const int counted = planned - left_out;
  out.costs.pose_shift = statistic(field(samples, &Costs::pose_shift), counted, s);
  out.costs.path_length = statistic(field(samples, &Costs::path_length), counted, s);
  out.costs.swept_volume = statistic(field(samples, &Costs::swept_volume), counted, s);
  out.costs.weighted_swept_volume = statistic(field(samples, &Costs::weighted_swept_volume), counted, s);
  if (std::any_of(samples.begin(), samples.end(), [](const Outcome& o) { return !o.dropped.empty(); })) {
    // Samples dropped different objects: the statistic is of their whole step costs, falls
    // included, and the chosen sample's falls are the step's; what they do not cover is passive.
    std::vector<double> totals;
    for (const auto& o : samples) totals.push_back(o.cost(job.cost));
    out.costs.value(job.cost) = std::max(0.0, statistic(totals, counted, s) - out.drop_cost());
  }

  const std::string of = " of " + std::to_string(counted) + " samples";
  if (!std::isfinite(out.costs.value(job.cost))) {
    // The statistic failed: report why with the first failed sample's status.
    const auto failed =
        std::find_if(samples.begin(), samples.end(), [](const Outcome& o) { return has_infinite_cost(o.status); });
    out.status = failed->status;
    out.message = "sample " + std::to_string(failed - samples.begin() + 1) + of + ": " + failed->message;
    out.dropped.clear();  // a failed step loses nothing: falls belong to steps carried out
    out.child = without(job.configuration, job.active);
  } else if (over_budget) {
    // A bound over the pile as it stood, as one budget-stopped simulation reports it.
    out.costs.value(job.cost) = running / planned;
    out.dropped.clear();
    out.child = without(job.configuration, job.active);
    out.status = OutcomeStatus::exceeds_budget;
    out.message = "stopped after " + std::to_string(samples.size()) + of + ": the mean exceeds the budget";
  } else {
    int failures = 0;
    for (const auto& o : samples) failures += has_infinite_cost(o.status) ? 1 : 0;
    out.status = OutcomeStatus::ok;
    out.message = (mean ? std::string("mean") : "quantile " + std::to_string(s.quantile).substr(0, 4)) + of;
    if (failures > 0) out.message += " (" + std::to_string(failures) + " failed)";
    if (left_out > 0)
      out.message +=
          "; " + std::to_string(left_out) + " perturbed cop" + (left_out > 1 ? "ies" : "y") + " did not rest, left out";
  }
  return out;
}

}  // namespace sda
