#include "coordinator/search/pile_merge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>

namespace sda {
namespace {

// What an object that does not move adds to a step's cost (common/costs/costs.h).
double resting_cost(CostKind cost) { return is_volume_cost(cost) ? 1.0 : 0.0; }

int weakness(PlanStatus status) {
  switch (status) {
    case PlanStatus::optimal:
      return 0;
    case PlanStatus::gap_reached:
      return 1;
    case PlanStatus::time_limit:
      return 2;
    case PlanStatus::interrupted:
      return 3;
  }
  return 3;
}

void add(SearchStatistics& into, const SearchStatistics& s) {
  into.simulated = saturating_add(into.simulated, s.simulated);
  into.known_subtree = saturating_add(into.known_subtree, s.known_subtree);
  into.bound = saturating_add(into.bound, s.bound);
  into.active_moved = saturating_add(into.active_moved, s.active_moved);
  into.out_of_workspace = saturating_add(into.out_of_workspace, s.out_of_workspace);
  into.planning_failure = saturating_add(into.planning_failure, s.planning_failure);
  into.gripper_blocked = saturating_add(into.gripper_blocked, s.gripper_blocked);
  into.other_failure = saturating_add(into.other_failure, s.other_failure);
  into.unexplored = saturating_add(into.unexplored, s.unexplored);
  into.significant += s.significant;
  into.simulations_run += s.simulations_run;
  into.simulations_unnecessary += s.simulations_unnecessary;
  into.cache_entries += s.cache_entries;
  into.warm_start_entries += s.warm_start_entries;
  into.warm_start_reused += s.warm_start_reused;
  into.fallbacks += s.fallbacks;
  into.grasps_given_up += s.grasps_given_up;
  into.given_up_wall_time += s.given_up_wall_time;
  into.simulation_wall_time += s.simulation_wall_time;
}

// One merged sequence from one ranked sequence per pile.
RankedSequence interleave(const std::vector<const RankedSequence*>& chosen, const std::vector<Configuration>& roots,
                          CostKind cost) {
  const double u = resting_cost(cost);
  const std::size_t piles = chosen.size();
  std::size_t total = 0;
  for (const auto* seq : chosen) total += seq->steps.size();
  std::vector<std::size_t> next(piles, 0);
  std::vector<Configuration> remaining = roots;  // each pile's objects and their current poses
  RankedSequence out;
  for (std::size_t n = 0; n < total; ++n) {
    std::size_t g = piles;
    for (std::size_t p = 0; p < piles; ++p)
      if (next[p] < chosen[p]->steps.size() &&
          (g == piles || chosen[p]->steps[next[p]].object < chosen[g]->steps[next[g]].object))
        g = p;
    PlanStep step = chosen[g]->steps[next[g]++];
    // The other piles, untouched, stay in the step's result at their current poses.
    Configuration others;
    for (std::size_t p = 0; p < piles; ++p)
      if (p != g) others = merged(others, remaining[p]);
    const bool scene_last = n + 1 == total;
    if (step.simulated) {
      remaining[g] = step.outcome.child;
      if (remaining[g].objects.empty() && !scene_last) {
        // The rest of its pile fell out with it: the other piles, resting, are its passive objects.
        step.cost += u;
        step.outcome.costs.swept_volume = std::max(step.outcome.costs.swept_volume, u);
        step.outcome.costs.weighted_swept_volume = std::max(step.outcome.costs.weighted_swept_volume, u);
      }
    } else if (!scene_last) {
      step.last_of_pile = true;
      step.cost = u;
      step.outcome = Outcome{};
      step.outcome.costs.swept_volume = step.outcome.costs.weighted_swept_volume = u;
      remaining[g] = {};
    }
    if (step.simulated || step.last_of_pile) add_resting_objects(step.outcome, others);
    out.order.push_back(step.object);
    out.cost += step.cost;
    out.steps.push_back(std::move(step));
  }
  return out;
}

// The top_k best choices of one ranked sequence per pile, by summed cost: best-first over
// index vectors, each ranked list being sorted.
std::vector<std::vector<std::size_t>> best_choices(const std::vector<Plan>& plans, int top_k) {
  using Choice = std::vector<std::size_t>;
  auto total = [&](const Choice& c) {
    double sum = 0;
    for (std::size_t g = 0; g < c.size(); ++g) sum += plans[g].ranked[c[g]].cost;
    return sum;
  };
  auto later = [&](const Choice& a, const Choice& b) {
    const double ta = total(a), tb = total(b);
    return ta != tb ? ta > tb : a > b;
  };
  std::priority_queue<Choice, std::vector<Choice>, decltype(later)> open(later);
  std::set<Choice> seen;
  const Choice first(plans.size(), 0);
  open.push(first);
  seen.insert(first);
  std::vector<Choice> out;
  while (!open.empty() && static_cast<int>(out.size()) < top_k) {
    const Choice c = open.top();
    open.pop();
    out.push_back(c);
    for (std::size_t g = 0; g < c.size(); ++g) {
      Choice d = c;
      if (++d[g] < plans[g].ranked.size() && seen.insert(d).second) open.push(d);
    }
  }
  return out;
}

}  // namespace

Plan merge_pile_plans(const std::vector<Plan>& plans, const std::vector<Configuration>& roots, CostKind cost,
                      int top_k) {
  const double u = resting_cost(cost);
  const double joins = plans.empty() ? 0 : u * static_cast<double>(plans.size() - 1);
  Plan out;
  int objects = 0;
  double lower_bound = joins;
  bool all_have_sequences = true;
  double first_sequence = 0;
  for (std::size_t g = 0; g < plans.size(); ++g) {
    const Plan& p = plans[g];
    objects += static_cast<int>(roots[g].objects.size());
    out.piles.push_back(roots[g].objects);
    add(out.statistics, p.statistics);
    out.wall_time += p.wall_time;
    if (weakness(p.status) > weakness(out.status)) out.status = p.status;
    lower_bound += p.lower_bound;
    all_have_sequences = all_have_sequences && !p.ranked.empty();
    first_sequence =
        p.time_to_first_sequence < 0 || first_sequence < 0 ? -1 : first_sequence + p.time_to_first_sequence;
  }
  out.lower_bound = lower_bound;
  out.time_to_first_sequence = all_have_sequences ? first_sequence : -1;
  out.statistics.root = 1;
  out.statistics.full_tree = full_tree_size(objects);
  const std::int64_t covered = out.statistics.nodes_accounted();
  out.statistics.by_piles = out.statistics.full_tree > covered ? out.statistics.full_tree - covered : 0;

  if (all_have_sequences)
    for (const auto& choice : best_choices(plans, top_k)) {
      std::vector<const RankedSequence*> chosen;
      for (std::size_t g = 0; g < plans.size(); ++g) chosen.push_back(&plans[g].ranked[choice[g]]);
      out.ranked.push_back(interleave(chosen, roots, cost));
    }

  // The tree: each pile's below the best sequences of the piles before it.
  std::vector<int> prefix;
  for (std::size_t g = 0; g < plans.size(); ++g) {
    for (const TreeNode& node : plans[g].tree) {
      if (g > 0 && node.path.empty()) continue;  // one root
      TreeNode hung = node;
      hung.path.insert(hung.path.begin(), prefix.begin(), prefix.end());
      out.tree.push_back(std::move(hung));
    }
    out.tree_nodes_left_out += plans[g].tree_nodes_left_out;
    if (plans[g].ranked.empty()) break;
    for (int object : plans[g].ranked.front().order) prefix.push_back(object);
  }
  return out;
}

}  // namespace sda
