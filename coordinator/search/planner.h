// Manipulation sequence planning (paper Alg. 3–4): which object to take out first, then next,
// so that the summed step costs are least. A depth-first branch-and-bound over the lazily
// expanded tree of removal orders, with the similarity cache, implicit pruning of failed steps,
// exact top-K, and (mode best) an admissible lower bound and cheapest-first children.
//
// Parallelism without nondeterminism: expanding a node submits every child's simulation at
// once, and idle simulators speculate on the nodes the search would visit next, several levels
// ahead. The search consumes outcomes in its own fixed order, only ever reuses outcomes it has
// consumed, and reads a speculative outcome under the budget it has when it gets there. The
// plan is the same for any number of simulators (docs/search.md). The search itself is in
// branch_and_bound.h; this is its interface.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "common/search/job_dispatcher.h"
#include "common/search/plan_status.h"
#include "common/search/virtual_farm_dispatcher.h"
#include "coordinator/search/search_statistics.h"
#include "coordinator/search/similarity_cache.h"

namespace sda {

enum class SearchMode {
  paper,  // as the paper: children in object order, prune when the cost so far reaches the K-th best, no bound
  best,   // lower bound k − 1 for volume costs, cheapest child first, prune only above the K-th best
};

std::string_view to_string(SearchMode mode);
std::optional<SearchMode> parse_search_mode(std::string_view name);  // "paper", "best"

// Which known nodes speculation asks for first while simulators would idle (the plan is the
// same either way). bound is the default: replayed with every answer physics, it was as fast or
// faster than visit on wall8 and two generated containers at 64 and 256 workers, and within
// 2 % at 2 and 8 (docs/scaling.md#every-answer-physics).
enum class SpeculationOrder {
  visit,  // the order the depth-first search will visit them in
  bound,  // the least cost so far plus bound first: the nodes a proof cannot do without
};

struct PlannerSettings {
  SearchMode mode = SearchMode::best;
  CostKind cost = CostKind::weighted_swept_volume;
  PoseWeights weights = kPaperPoseWeights;
  int top_k = 2;           // 2 gives the paper's second-ranked sequence
  double threshold = 2.0;  // for the "significant movement" statistic
  bool use_cache = true;
  SimilarityTolerance tolerance;
  bool record_trajectories = false;
  bool local = false;                       // ask for locality in every job (Job::local)
  EngineKind engine = EngineKind::simbody;  // every job's (Job::engine)
  SamplingSettings sampling;                // robust planning: each node's cost is a statistic over K samples
  // What a step that makes an object fall out costs (Job::drops): infinite, the paper's, ends
  // the order there; finite prices the fall and leaves the object out of the pile below.
  DropPolicy drops = DropPolicy::infinite;
  // The planner's price on events (common/search/events.h): each passive object a step drops,
  // lets fall more than kFallHeight or turns more than kTipAngle adds this to the step's cost in
  // the search and in greedy's ranking, so that orders are chosen for fewer events as well as
  // less displacement. The costs a simulation reports and a closed loop realises are unchanged.
  // Only ok steps carry it, so the bound stays admissible. 0: the paper's costs alone.
  double event_cost = 0;
  SpeculationOrder speculation = SpeculationOrder::bound;
  // A removal that moved every other object less than the similarity tolerance leaves its
  // parent's configuration without the removed object, to the bit, rather than the poses the
  // simulation ended with: what a robot's world model would assume. Speculation can then ask for
  // a child's children before its outcome is back (docs/scaling.md#predicted-children), and any
  // number of simulators still simulates the same configurations. The outcome's own poses are
  // kept in the plan's steps.
  bool predict_children = false;
  // Lookahead depth: a node this many removals below the root is a leaf, the rest of its
  // removals priced at the admissible bound, so that the "sequences" ranked are the best first
  // `horizon` removals (what a depth-limited lookahead decides). 0: whole orders.
  int horizon = 0;
  // Termination. The search stops when the best sequence is within `gap` of the proven lower
  // bound ((best − bound) / best ≤ gap; 0 proves the optimum), after `time_limit` seconds, or
  // once *interrupt (borrowed, may be null) is true. The gap speaks of the best sequence only.
  double gap = 0;
  // Decisions that do not flip on noise: step costs are rounded to whole multiples of this, so
  // that costs equal within it tie, and ties go to the object order (RankedSequence). The search
  // stays exact on the rounded costs. 0: exact costs.
  double resolution = 0;
  double time_limit = std::numeric_limits<double>::infinity();  // [s]
  const std::atomic<bool>* interrupt = nullptr;
  // [s] The clock of the time limit and of the plan's timings; empty: the steady clock. A
  // virtual farm's (VirtualFarmDispatcher::now) makes them virtual seconds.
  std::function<double()> clock;
  // Nodes kept in Plan::tree for the report and its pictures: a 12-carton proof reached 346,049,
  // a 107 MB report and 840 MB of memory to write it. The search itself is not limited.
  std::size_t max_tree_nodes = 20000;
};

struct PlanStep {
  int object = -1;        // index into Scene::objects
  double cost = 0;        // this step's cost under the plan's cost kind
  bool simulated = true;  // false for the last object, removed with nothing left to disturb
  Outcome outcome;
  // With independent piles: the last object of its pile, not simulated; only other piles,
  // which it cannot reach, are left (pile_merge.h).
  bool last_of_pile = false;
};

// Ties are broken by the removal order's object indices, lexicographically.
struct RankedSequence {
  std::vector<int> order;  // object indices, first removed first
  double cost = 0;         // Σ step costs
  std::vector<PlanStep> steps;
};

struct PlanProgress {
  std::int64_t simulated = 0, pruned = 0, in_flight = 0, full_tree = 0;
  double best_cost = 0;    // infinity until a sequence is complete
  double lower_bound = 0;  // no sequence costs less (proven)
  double elapsed = 0;      // [s]
};

// One node of the search tree as the search met it, for pictures of the tree (sda tree, sda view).
struct TreeNode {
  std::vector<int> path;  // objects removed from the root to reach it; its parent drops the last
  // simulated | cached (reused, or under a reused node) | bound (cut by the K-th best cost) |
  // a failure status (active_moved, out_of_workspace, …) | last (the final object, not simulated)
  std::string outcome;
  double cost = 0;  // this step's cost; infinite for failures and unsimulated cuts
};

// What can still be done when no removal order avoids an infinite-cost step: the longest
// order of finite steps, then the cheapest, then the least by object indices (as ranked
// sequences tie); and for each object left, why removing it next cannot be done.
struct PartialPlan {
  RankedSequence taken;  // the finite steps, first removed first; empty when none is possible
  struct Left {
    int object = -1;                           // index into Scene::objects
    OutcomeStatus status = OutcomeStatus::ok;  // of removing it next, after `taken`
    std::string message;
  };
  std::vector<Left> left;  // every object still there, in the configuration's order
};

struct Plan {
  std::vector<RankedSequence> ranked;    // finite sequences, best first, at most top_k
  std::vector<TreeNode> tree;            // the nodes the search reached, in the order it did, up to
                                         // the settings' max_tree_nodes
  std::int64_t tree_nodes_left_out = 0;  // reached beyond that
  SearchStatistics statistics;
  double wall_time = 0;               // [s]
  double time_to_first_sequence = 0;  // [s], or −1 when none was found
  // Each time the best sequence got cheaper: when [s, on the plan's clock] and its cost. The
  // anytime quality of the search: the best known at any time is the last entry before it.
  std::vector<std::pair<double, double>> improvements;
  PlanStatus status = PlanStatus::optimal;
  // No removal order costs less than this: the best sequence's cost once optimal, infinity when
  // the search proved that no finite sequence exists.
  double lower_bound = 0;
  // Planned by independent piles: each pile's objects; empty when planned whole.
  std::vector<std::vector<int>> piles;
  // When `ranked` is empty: the most the search found that can be taken out, and what stops
  // the rest (the best so far if it stopped early).
  std::optional<PartialPlan> partial;
  // Planned on a virtual farm (--virtual-workers): what its clock and lanes did. wall_time is
  // then virtual.
  std::optional<VirtualFarmFigures> virtual_farm;
  // (best − lower bound) / best: 0 when optimal, infinity while no sequence is known.
  double gap() const;
};

// The job that removes `active` from `configuration` as these settings ask: the cost and its
// weights, the engine, locality and drops. Its budget, sampling, priority and trajectories are
// the caller's (the search's and a policy's one-step removals differ there).
Job removal_job(const PlannerSettings& settings, const Configuration& configuration, int active);

// What the settings' event cost adds to a step from `before` that gave `outcome`: event_cost per
// event (common/search/events.h) of an ok step, else 0.
double event_price(const PlannerSettings& settings, const Configuration& before, const Outcome& outcome);
// What a step is ranked by, in the search and in the policies' choices: its cost under the
// settings, plus its event price. Predictions and realised costs stay the cost alone.
double ranking_cost(const PlannerSettings& settings, const Configuration& before, const Outcome& outcome);

// An outcome known from before the search (a warm start), used as if the search had simulated it.
struct KnownOutcome {
  Configuration configuration;
  int active = -1;
  Outcome outcome;
};

// What a Planner calls back as the search goes on; any may be empty.
struct PlannerHooks {
  std::function<void(const PlanProgress&)> progress;
  std::function<void(double, double)> bound;
  std::function<void(const Configuration&, int, const Outcome&)> outcome;
};

class Planner {
 public:
  // Both references are borrowed for the planner's lifetime.
  Planner(const Scene& scene, JobDispatcher& dispatcher, PlannerSettings settings);

  void on_progress(std::function<void(const PlanProgress&)> callback) { hooks_.progress = std::move(callback); }
  // Called when the K-th best cost (the bound a branch must beat) improves: limit, best.
  void on_bound(std::function<void(double, double)> callback) { hooks_.bound = std::move(callback); }
  // Called for every simulated outcome the search uses: the configuration it was removed from, the object.
  void on_outcome(std::function<void(const Configuration&, int, const Outcome&)> callback) {
    hooks_.outcome = std::move(callback);
  }
  // An outcome known from before (a warm start), used as if the search had simulated it.
  void preload(const Configuration& configuration, int active, const Outcome& outcome) {
    preloaded_.push_back({configuration, active, outcome});
  }
  // `root` is the settled configuration of every object to remove.
  Plan plan(const Configuration& root);

 private:
  const Scene* scene_;
  JobDispatcher* dispatcher_;
  PlannerSettings settings_;
  std::vector<KnownOutcome> preloaded_;
  PlannerHooks hooks_;
};

}  // namespace sda
