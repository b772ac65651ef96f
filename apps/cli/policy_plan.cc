#include "apps/cli/policy_plan.h"

#include <chrono>

#include "common/search/thread_pool_dispatcher.h"

namespace sda::cli {

PolicyPlan plan_with_policy(const PlanRun& run, PolicyKind kind, const Outcome& settled, int workers) {
  ThreadPoolDispatcher dispatcher(run.stack, workers);
  const auto policy = make_policy(kind, {&run.scene, &dispatcher, run.settings, run.settings.sampling.seed, true});
  const auto start = std::chrono::steady_clock::now();
  PolicyPlan p;
  p.rollout = roll_out(*policy, settled.child, dispatcher, run.settings);
  p.plan.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.plan.statistics.simulations_run = p.rollout.simulations;
  p.plan.statistics.full_tree = full_tree_size(static_cast<int>(settled.child.objects.size()));
  if (p.rollout.complete) p.plan.ranked.push_back(p.rollout.sequence);
  return p;
}

}  // namespace sda::cli
