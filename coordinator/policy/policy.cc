#include "coordinator/policy/policy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/util/enum_names.h"
#include "coordinator/policy/removals.h"
#include "coordinator/policy/rollout.h"
#include "coordinator/search/heuristic_orders.h"

namespace sda {
namespace {

constexpr EnumNames<PolicyKind, 5> kPolicyNames{{{PolicyKind::sda, "sda"},
                                                 {PolicyKind::greedy, "greedy"},
                                                 {PolicyKind::top_first, "top-first"},
                                                 {PolicyKind::front_first, "front-first"},
                                                 {PolicyKind::random, "random"}}};

// [s] on the settings' clock (a virtual farm's: planning times in virtual seconds), else the steady clock.
double now(const PlannerSettings& settings) {
  return settings.clock ? settings.clock()
                        : std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The planned cost of each of `sequence`'s steps, then NaN up to `size`.
std::vector<double> step_costs(const RankedSequence& sequence, std::size_t size) {
  std::vector<double> costs(size, NAN);
  for (std::size_t i = 0; i < sequence.steps.size() && i < size; ++i) costs[i] = sequence.steps[i].cost;
  return costs;
}

// top-first, front-first, random: an order from the perception alone, which is also the whole
// order they would follow without perceiving again.
class RuleOfThumb final : public Policy {
 public:
  RuleOfThumb(PolicyKind kind, const PolicyContext& context) : kind_(kind), context_(context) {}
  Decision decide(const Configuration& perceived, bool) override {
    const double start = now(context_.settings);
    Decision d;
    if (kind_ == PolicyKind::top_first) d.preference = top_first_order(*context_.scene, perceived);
    if (kind_ == PolicyKind::front_first) d.preference = front_first_order(*context_.scene, perceived);
    if (kind_ == PolicyKind::random) d.preference = random_order(perceived, context_.seed);
    d.order = d.preference;
    d.planning_time = now(context_.settings) - start;
    return d;
  }
  PolicyKind kind() const override { return kind_; }

 private:
  PolicyKind kind_;
  PolicyContext context_;
};

// One step of lookahead: every removal simulated, cheapest first (failures last, ties by index).
class Greedy final : public Policy {
 public:
  explicit Greedy(const PolicyContext& context) : context_(context) {}
  Decision decide(const Configuration& perceived, bool whole_order) override {
    const double start = now(context_.settings);
    Decision d;
    d.simulated = simulate_removals(*context_.dispatcher, context_.settings, perceived, perceived.objects);
    d.simulations = static_cast<std::int64_t>(d.simulated.size());
    d.preference = perceived.objects;
    const auto cost = [&](int object) { return d.simulated.at(object).cost(context_.settings.cost); };
    const auto ranked = [&](int object) {  // with the event cost's price, which predicts no damage
      return ranking_cost(context_.settings, perceived, d.simulated.at(object));
    };
    std::stable_sort(d.preference.begin(), d.preference.end(), [&](int a, int b) { return ranked(a) < ranked(b); });
    for (int object : d.preference) {
      d.predicted[object] = cost(object);
      d.grasps[object] = d.simulated.at(object).grasp;
    }
    if (whole_order) {
      Greedy again(context_);
      const Rollout r = roll_out(again, perceived, *context_.dispatcher, context_.settings);
      d.order = r.sequence.order;
      d.order_predicted = step_costs(r.sequence, d.order.size());
      d.simulations += r.simulations;
      for (int object : d.preference)  // a rollout stuck early still names every object
        if (std::find(d.order.begin(), d.order.end(), object) == d.order.end()) d.order.push_back(object);
    }
    d.planning_time = now(context_.settings) - start;
    return d;
  }
  PolicyKind kind() const override { return PolicyKind::greedy; }

 private:
  PolicyContext context_;
};

// The configuration itself, to the bit (the planner hands its root back as it was given).
bool is_root(const Configuration& c, const Configuration& root) {
  if (c.objects != root.objects) return false;
  for (std::size_t i = 0; i < c.poses.size(); ++i)
    if (c.poses[i].position != root.poses[i].position ||
        c.poses[i].orientation.coeffs() != root.poses[i].orientation.coeffs())
      return false;
  return true;
}

// The search. Its first removal is the best sequence's; should that fail, the next are the
// other first removals by their simulated cost (with none found in time: all of them, by cost). Every outcome it used
// is kept and preloaded into the next decision's search: a configuration that comes up again, within the similarity
// tolerance, is not simulated again (docs/benchmark.md#reuse-across-replans).
class Search final : public Policy {
 public:
  explicit Search(const PolicyContext& context) : context_(context) {}
  Decision decide(const Configuration& perceived, bool) override {
    const double start = now(context_.settings);
    Planner planner(*context_.scene, *context_.dispatcher, context_.settings);
    if (progress_) planner.on_progress(progress_);
    if (context_.reuse_outcomes)
      for (const auto& k : known_) planner.preload(k.configuration, k.active, k.outcome);
    std::vector<Known> used;
    planner.on_outcome([&](const Configuration& c, int active, const Outcome& o) {
      if (used.size() < kKeptOutcomes) used.push_back({c, active, o});
    });
    const Plan plan = planner.plan(perceived);
    Decision d;
    d.simulations = plan.statistics.simulations_run;
    d.reused = plan.statistics.warm_start_reused;
    d.status = plan.status;
    d.lower_bound = plan.lower_bound;
    d.gap = plan.gap();
    if (plan.partial) d.left = plan.partial->left;
    // The root's children by cost. A search stopped early (--time-limit) may not have them all:
    // the missing ones are simulated here, so that its choices never know less than greedy's.
    std::map<int, double> first_costs, first_ranks;  // ranks: with the event cost's price
    const auto note_first = [&](int object, const Outcome& o) {
      first_costs.emplace(object, o.cost(context_.settings.cost));
      first_ranks.emplace(object, ranking_cost(context_.settings, perceived, o));
      d.grasps.emplace(object, o.grasp);
    };
    for (const auto* list : {&used, &known_})
      for (const auto& k : *list)
        if ((list == &used || context_.reuse_outcomes) && is_root(k.configuration, perceived))
          note_first(k.active, k.outcome);
    std::vector<int> missing;
    for (int object : perceived.objects)
      if (!first_costs.count(object)) missing.push_back(object);
    if (!missing.empty()) {
      for (const auto& [object, outcome] :
           simulate_removals(*context_.dispatcher, context_.settings, perceived, missing)) {
        note_first(object, outcome);
        used.push_back({perceived, object, outcome});
      }
      d.simulations += static_cast<std::int64_t>(missing.size());
    }
    std::vector<std::pair<double, int>> firsts;
    for (const auto& [object, rank] : first_ranks) firsts.emplace_back(rank, object);
    std::stable_sort(firsts.begin(), firsts.end());
    d.predicted = first_costs;
    if (!plan.ranked.empty()) {
      d.order = plan.ranked.front().order;
      d.order_predicted = step_costs(plan.ranked.front(), d.order.size());
      d.preference.push_back(d.order.front());
    } else if (plan.partial && !plan.partial->taken.order.empty()) {
      // No order avoids an infinite step: the one that takes out the most, least damaged, first.
      d.order = plan.partial->taken.order;
      d.order_predicted = step_costs(plan.partial->taken, d.order.size());
      d.preference.push_back(d.order.front());
    }
    for (const auto& [cost, object] : firsts)
      if (std::find(d.preference.begin(), d.preference.end(), object) == d.preference.end())
        d.preference.push_back(object);
    for (int object : perceived.objects)
      if (std::find(d.preference.begin(), d.preference.end(), object) == d.preference.end())
        d.preference.push_back(object);
    // A lookahead (PlannerSettings::horizon) plans its first removals only: the rest follow
    // the preference.
    for (int object : d.preference)
      if (std::find(d.order.begin(), d.order.end(), object) == d.order.end()) d.order.push_back(object);
    d.order_predicted.resize(d.order.size(), NAN);
    for (auto& k : used)
      if (known_.size() < kKeptOutcomes) known_.push_back(std::move(k));
    d.planning_time = now(context_.settings) - start;
    return d;
  }
  PolicyKind kind() const override { return PolicyKind::sda; }
  void on_progress(std::function<void(const PlanProgress&)> callback) override { progress_ = std::move(callback); }

 private:
  std::function<void(const PlanProgress&)> progress_;
  // Outcomes kept for warm starts: a few MB, far more than one pile's replans use.
  static constexpr std::size_t kKeptOutcomes = 20000;
  struct Known {
    Configuration configuration;
    int active;
    Outcome outcome;
  };
  PolicyContext context_;
  std::vector<Known> known_;
};

}  // namespace

std::string_view to_string(PolicyKind kind) { return name_of(kPolicyNames, kind); }

std::optional<PolicyKind> parse_policy_kind(std::string_view name) { return parse_name(kPolicyNames, name); }

std::unique_ptr<Policy> make_policy(PolicyKind kind, const PolicyContext& context) {
  if (!context.scene) throw std::invalid_argument("a policy needs its scene");
  if ((kind == PolicyKind::sda || kind == PolicyKind::greedy) && !context.dispatcher)
    throw std::invalid_argument(std::string(to_string(kind)) + " simulates, and needs a dispatcher");
  if (kind == PolicyKind::sda) return std::make_unique<Search>(context);
  if (kind == PolicyKind::greedy) return std::make_unique<Greedy>(context);
  return std::make_unique<RuleOfThumb>(kind, context);
}

}  // namespace sda
