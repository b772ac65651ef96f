// A policy other than the search planned as a whole order (`sda plan --policy greedy`,
// sdafarm.plan(policy=…)): its rollout in simulation, as a Plan the report and page read.
#pragma once

#include "apps/cli/plan_run.h"
#include "coordinator/policy/policy.h"
#include "coordinator/policy/rollout.h"

namespace sda::cli {

struct PolicyPlan {
  Plan plan;        // the rollout's sequence as the one ranked, when it is complete
  Rollout rollout;  // the steps, also when it stopped early, and why
};

// Rolls `kind` out from `settled` with `workers` simulator threads.
PolicyPlan plan_with_policy(const PlanRun& run, PolicyKind kind, const Outcome& settled, int workers);

}  // namespace sda::cli
