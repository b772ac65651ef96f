#include "worker/synthetic/synthetic_simulator.h"

#include "common/costs/cost_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

namespace sda {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

}  // namespace

Configuration synthetic_configuration(int objects) {
  Configuration c;
  for (int i = 0; i < objects; ++i) {
    c.objects.push_back(i);
    Pose p;
    p.position = {0.5 * i, 0, 0};
    c.poses.push_back(p);
  }
  return c;
}

Outcome SyntheticSimulator::settle(const Configuration& configuration) const {
  Outcome out;
  out.child = configuration;
  return out;
}

Outcome SyntheticSimulator::simulate(const Job& job) const {
  ++calls_;
  if (delay_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_));
  std::uint64_t h = mix(seed_, static_cast<std::uint64_t>(job.active));
  for (std::size_t i = 0; i < job.configuration.objects.size(); ++i) {
    h = mix(h, static_cast<std::uint64_t>(job.configuration.objects[i]));
    for (int k = 0; k < 3; ++k)  // positions are on a 10 cm lattice: round to it
      h = mix(h, static_cast<std::uint64_t>(std::llround(job.configuration.poses[i].position[k] * 10) + 1000));
  }
  std::mt19937_64 rng(h);
  std::uniform_real_distribution<double> u(0, 1);
  std::exponential_distribution<double> e(3.0);

  Outcome out;
  out.job_id = job.id;
  if (u(rng) < failure_rate_) {
    const OutcomeStatus failures[] = {OutcomeStatus::active_moved, OutcomeStatus::out_of_workspace,
                                      OutcomeStatus::planning_failure};
    out.status = failures[rng() % 3];
  }
  const bool calm = u(rng) < 0.4;
  for (std::size_t i = 0; i < job.configuration.objects.size(); ++i) {
    if (job.configuration.objects[i] == job.active) continue;
    Pose p = job.configuration.poses[i];
    if (!calm && u(rng) < 0.5) p.position[rng() % 3] += (rng() % 2 ? 0.1 : -0.1);
    out.child.objects.push_back(job.configuration.objects[i]);
    out.child.poses.push_back(p);
  }
  if (out.child.objects.empty()) return out;  // nothing passive: every cost 0
  out.costs.swept_volume = 1 + e(rng);
  out.costs.weighted_swept_volume = out.costs.swept_volume + e(rng);
  out.costs.pose_shift = 0.1 * u(rng);
  out.costs.path_length = out.costs.pose_shift + 0.1 * u(rng);
  if (job.drops == DropPolicy::finite && out.status == OutcomeStatus::out_of_workspace) {
    // With finite drops the step goes on: one or two passive objects fall out, each at a cost ≥ 1.
    out.status = OutcomeStatus::ok;
    const std::size_t falls = std::min<std::size_t>(out.child.objects.size(), 1 + rng() % 2);
    for (std::size_t f = 0; f < falls; ++f) {
      const std::size_t at = rng() % out.child.objects.size();
      out.dropped.push_back({out.child.objects[at], 0.5, 1 + 2 * u(rng), out.child.poses[at]});  // left where it was
      out.child.objects.erase(out.child.objects.begin() + static_cast<std::ptrdiff_t>(at));
      out.child.poses.erase(out.child.poses.begin() + static_cast<std::ptrdiff_t>(at));
    }
    std::sort(out.dropped.begin(), out.dropped.end(), [](const Drop& a, const Drop& b) { return a.object < b.object; });
    if (out.child.objects.empty()) out.costs = {};  // nothing left to disturb: only the falls cost
  }
  // Less one per fall: what a budget bounds (CostTracker::running); the full cost is a valid bound.
  const double bounded = out.costs.value(job.cost) + out.drop_cost() - static_cast<double>(out.dropped.size());
  if (out.status == OutcomeStatus::ok && is_monotone_cost(job.cost) && bounded > job.budget) {
    out.status = OutcomeStatus::exceeds_budget;
    out.costs.value(job.cost) = bounded;
    for (const Drop& d : out.dropped) {  // a budget-stopped step reports the pile as it stood
      const auto at = std::lower_bound(out.child.objects.begin(), out.child.objects.end(), d.object);
      const auto slot = std::find(job.configuration.objects.begin(), job.configuration.objects.end(), d.object);
      out.child.poses.insert(
          out.child.poses.begin() + (at - out.child.objects.begin()),
          job.configuration.poses[static_cast<std::size_t>(slot - job.configuration.objects.begin())]);
      out.child.objects.insert(at, d.object);
    }
    out.dropped.clear();
  }
  return out;
}

}  // namespace sda
