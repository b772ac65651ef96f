// What a robot does next, given what it perceives: the search (sda) or a baseline a robot would
// use without it (docs/benchmark.md#policies). Policies see only the perceived configuration.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "common/search/job_dispatcher.h"
#include "coordinator/search/planner.h"

namespace sda {

enum class PolicyKind {
  sda,          // the search: the gentlest whole removal order, its first removal
  greedy,       // one step of lookahead: simulate removing each object, take the cheapest
  top_first,    // the highest object (its highest point)
  front_first,  // the front row (within 5 cm of the object nearest the access side), highest first
  random,       // a seeded shuffle
};

std::string_view to_string(PolicyKind kind);
std::optional<PolicyKind> parse_policy_kind(std::string_view name);  // "sda", "greedy", "top-first", …

struct Decision {
  // Every object of the perceived configuration, the one to remove first first: a robot whose
  // removal fails tries the next.
  std::vector<int> preference;
  // The whole order it would follow from here without perceiving again (--replan never); filled
  // when asked for.
  std::vector<int> order;
  // Outcomes it simulated on the perceived configuration, by object (greedy).
  std::map<int, Outcome> simulated;
  // What it predicts removing each object next costs, where it simulated that (sda, greedy);
  // and, with the whole order, what each step of `order` costs as planned (NaN where the plan
  // does not say: a lookahead's later steps, a rollout stuck early). The closed loop holds
  // these against what the world then did (docs/benchmark.md#how-far-the-predictions-hold).
  std::map<int, double> predicted;
  std::vector<double> order_predicted;
  // The grasp candidate each simulated first removal used ("access", "top", …), by object.
  std::map<int, std::string> grasps;
  // sda: how its search ended and what it proved of every order (Plan::status, lower_bound,
  // gap()); and when no order takes everything out, what stops the rest after the most it can.
  std::optional<PlanStatus> status;
  double lower_bound = NAN, gap = NAN;
  std::vector<PartialPlan::Left> left;
  double planning_time = 0;      // [s]
  std::int64_t simulations = 0;  // simulations run to decide
  std::int64_t reused = 0;       // outcomes of earlier decisions reused (sda's warm start)
};

class Policy {
 public:
  virtual ~Policy() = default;
  // `whole_order`: also fill Decision::order.
  virtual Decision decide(const Configuration& perceived, bool whole_order) = 0;
  virtual PolicyKind kind() const = 0;
  // sda: `callback` hears each search's progress, about once a second (sda serve streams it).
  virtual void on_progress(std::function<void(const PlanProgress&)> callback) { (void)callback; }
};

// What policies that simulate need: the scene, where jobs go, and the planner's settings (cost,
// weights, engine, search). All borrowed for the policy's lifetime.
struct PolicyContext {
  const Scene* scene = nullptr;
  JobDispatcher* dispatcher = nullptr;
  PlannerSettings settings;
  std::uint64_t seed = 0;      // random's
  bool reuse_outcomes = true;  // sda: preload every earlier decision's outcomes (a warm start)
};

std::unique_ptr<Policy> make_policy(PolicyKind kind, const PolicyContext& context);

}  // namespace sda
