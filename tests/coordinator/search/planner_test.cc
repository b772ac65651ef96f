// Tests coordinator/search/planner.h against exhaustive enumeration, on the synthetic simulator.
#include "coordinator/search/planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "common/search/sampling_simulator.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/search/virtual_farm_dispatcher.h"
#include "tests/doubles/settles_as_given.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

struct Ranked {
  double cost;
  std::vector<int> order;
  bool operator<(const Ranked& o) const { return cost < o.cost || (cost == o.cost && order < o.order); }
};

// One removal of `active` from `c`, as the search's jobs ask for it (weighted swept volume).
Outcome removal(const Simulator& sim, const Configuration& c, int active) {
  Job job;
  job.configuration = c;
  job.active = active;
  return sim.simulate(job);
}

// The synthetic simulator's events: it turns nothing, but moves objects 10 cm along an axis, and
// one moved 10 cm down fell (more than events.h's 5 cm); each object dropped out is one more.
int falls(const Configuration& before, const Outcome& o) {
  int n = static_cast<int>(o.dropped.size());
  for (std::size_t i = 0; i < o.child.objects.size(); ++i)
    for (std::size_t j = 0; j < before.objects.size(); ++j)
      if (before.objects[j] == o.child.objects[i] &&
          before.poses[j].position.z() - o.child.poses[i].position.z() > 0.05)
        ++n;
  return n;
}

// Every removal order, simulated step by step with no cache and no pruning; finite ones only.
// With finite drops an order ends when nothing is left: its last step may take the rest out.
// Given a `depth`, every prefix of that many steps instead (or fewer, where the pile is empty
// or one object is left, which is then taken last), priced at its steps' costs plus
// `rest_bound(k)` for the k objects it leaves: what a lookahead ranks.
void enumerate(const Simulator& sim, CostKind kind, const Configuration& c, double cost, std::vector<int> order,
               std::vector<Ranked>& out, const SamplingSettings& sampling = {}, DropPolicy drops = DropPolicy::infinite,
               int depth = std::numeric_limits<int>::max(), const std::function<double(std::size_t)>& rest_bound = {},
               double event_cost = 0) {
  if (c.objects.size() <= 1) {
    if (!c.objects.empty()) order.push_back(c.objects[0]);
    out.push_back({cost, order});
    return;
  }
  if (static_cast<int>(order.size()) == depth) {
    out.push_back({cost + rest_bound(c.objects.size()), order});
    return;
  }
  for (int active : c.objects) {
    Job job;
    job.configuration = c;
    job.active = active;
    job.cost = kind;
    job.sampling = sampling;
    job.drops = drops;
    const Outcome o = sim.simulate(job);
    if (has_infinite_cost(o.status)) continue;
    std::vector<int> next = order;
    next.push_back(active);
    const double events = o.status == OutcomeStatus::ok ? falls(c, o) : 0;
    enumerate(sim, kind, o.child, cost + (o.cost(kind) + event_cost * events), next, out, sampling, drops, depth,
              rest_bound, event_cost);
  }
}

std::vector<Ranked> exhaustive_top(const Simulator& sim, CostKind kind, const Configuration& root, int k,
                                   const SamplingSettings& sampling = {}, DropPolicy drops = DropPolicy::infinite) {
  std::vector<Ranked> all;
  enumerate(sim, kind, root, 0, {}, all, sampling, drops);
  std::sort(all.begin(), all.end());
  if (static_cast<int>(all.size()) > k) all.resize(k);
  return all;
}

// The plan's ranked sequences are the enumeration's, and each one's cost is the sum of its steps'.
void expect_exhaustive_ranking(const Plan& plan, const std::vector<Ranked>& expected) {
  ASSERT_EQ(plan.ranked.size(), expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) {
    EXPECT_EQ(plan.ranked[r].cost, expected[r].cost);
    EXPECT_EQ(plan.ranked[r].order, expected[r].order);
    double sum = 0;
    for (const auto& step : plan.ranked[r].steps) sum += step.cost;
    EXPECT_DOUBLE_EQ(sum, plan.ranked[r].cost);
  }
}

Plan plan_with(const Simulator& sim, const Configuration& root, PlannerSettings settings, int threads) {
  ThreadPoolDispatcher dispatcher(sim, threads);
  const Scene scene;  // the synthetic simulator needs no scene
  return Planner(scene, dispatcher, settings).plan(root);
}

// Plans on a virtual farm whose clock is the planner's; `virtual_end` (if given) gets the
// farm's virtual time once the plan is done.
Plan plan_on_virtual_farm(const Simulator& sim, const Configuration& root, VirtualFarmSettings farm_settings,
                          PlannerSettings settings = {}, double* virtual_end = nullptr) {
  VirtualFarmDispatcher farm(sim, farm_settings);
  settings.clock = [&farm] { return farm.now(); };
  const Scene scene;
  Plan plan = Planner(scene, farm, settings).plan(root);
  if (virtual_end) *virtual_end = farm.now();
  return plan;
}

// The same sequences ranked in the same order at the same costs, to the bit.
void expect_same_ranking(const Plan& plan, const Plan& reference) {
  ASSERT_EQ(plan.ranked.size(), reference.ranked.size());
  for (std::size_t r = 0; r < plan.ranked.size(); ++r) {
    EXPECT_EQ(plan.ranked[r].order, reference.ranked[r].order);
    EXPECT_EQ(plan.ranked[r].cost, reference.ranked[r].cost);
  }
}

void expect_adds_up(const SearchStatistics& s, int objects) {
  EXPECT_EQ(s.full_tree, full_tree_size(objects));
  EXPECT_EQ(s.nodes_accounted(), s.full_tree)
      << "root " << s.root << " simulated " << s.simulated << " known " << s.known_subtree << " bound " << s.bound
      << " moved " << s.active_moved << " out " << s.out_of_workspace << " planning " << s.planning_failure;
  EXPECT_GE(s.simulations_run, s.simulated);
  EXPECT_EQ(s.simulations_run - s.simulations_unnecessary, s.simulated);
}

TEST(Planner, SearchModesAndStatusesReadTheirNames) {
  EXPECT_EQ(parse_search_mode("paper"), SearchMode::paper);
  EXPECT_EQ(parse_search_mode(to_string(SearchMode::best)), SearchMode::best);
  EXPECT_EQ(parse_search_mode("fastest"), std::nullopt);
  for (PlanStatus s : {PlanStatus::optimal, PlanStatus::gap_reached, PlanStatus::time_limit, PlanStatus::interrupted})
    EXPECT_NE(to_string(s), "?") << static_cast<int>(s);
  EXPECT_EQ(to_string(PlanStatus::gap_reached), "gap_reached");  // the reports' and the wire's word
}

TEST(SearchStatistics, FullTreeSizeIsTheSumOfPermutationPrefixes) {
  // Σ n!/i!: n = 4 gives 1 + 4 + 12 + 24 = 41 (the paper's Fig. 3); n = 6 gives 1 + 6 + 30 + 120 + 360 + 720.
  EXPECT_EQ(full_tree_size(1), 1);
  EXPECT_EQ(full_tree_size(4), 41);
  EXPECT_EQ(full_tree_size(6), 1237);
  // Σ 20!/i! = ⌊e · 20!⌋ − 20! still fits int64; 21 objects (8.8e19) do not, and saturate.
  EXPECT_EQ(full_tree_size(20), 4180411311071440001);
  EXPECT_EQ(full_tree_size(21), kTreeSizeCap);
  EXPECT_EQ(full_tree_size(40), kTreeSizeCap);
}

// Runs the 200-instance comparison with the cache on or off: the README's claim is exactness
// without the cache; with it, the synthetic simulator makes reuse exact by design.
void expect_exhaustive_top_two_on_200_instances(bool use_cache) {
  int with_cache_hits = 0, with_failures = 0;
  for (int instance = 0; instance < 200; ++instance) {
    const int n = 3 + instance % 4;
    const CostKind kind = instance % 3 == 2 ? CostKind::path_length : CostKind::weighted_swept_volume;
    const SyntheticSimulator sim(1000 + instance);
    const Configuration root = synthetic_configuration(n);
    const std::vector<Ranked> expected = exhaustive_top(sim, kind, root, 2);
    for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
      PlannerSettings settings;
      settings.mode = mode;
      settings.cost = kind;
      settings.top_k = 2;
      settings.use_cache = use_cache;
      const Plan plan = plan_with(sim, root, settings, 1);
      SCOPED_TRACE("instance " + std::to_string(instance) + " mode " + std::string(to_string(mode)) +
                   (use_cache ? " cache on" : " cache off"));
      expect_exhaustive_ranking(plan, expected);
      expect_adds_up(plan.statistics, n);
      with_cache_hits += plan.statistics.known_subtree > 0;
      with_failures +=
          plan.statistics.active_moved + plan.statistics.out_of_workspace + plan.statistics.planning_failure > 0;
    }
  }
  // The instances must exercise what they test: with the cache, reuse; without, none.
  if (use_cache) {
    EXPECT_GT(with_cache_hits, 20);
  } else {
    EXPECT_EQ(with_cache_hits, 0);
  }
  EXPECT_GT(with_failures, 100);
}

TEST(Planner, BothModesFindTheExhaustiveTopTwoOn200RandomInstances) {
  expect_exhaustive_top_two_on_200_instances(true);
}

TEST(Planner, WithoutTheCacheBothModesFindTheExhaustiveTopTwo) { expect_exhaustive_top_two_on_200_instances(false); }

// Finite drops: a step that makes objects fall out costs their drop costs (each ≥ 1) and leaves
// them out of the pile below, so the bound (one per object left, less one) must still never cut
// an order that belongs in the top K, with or without the cache, on any number of simulators.
TEST(Planner, WithFiniteDropsBothModesFindTheExhaustiveTopThree) {
  int plans_with_drops = 0, emptied_by_a_drop = 0;
  for (int instance = 0; instance < 150; ++instance) {
    const int n = 3 + instance % 4;
    const CostKind kind = instance % 3 == 2 ? CostKind::path_length : CostKind::weighted_swept_volume;
    const SyntheticSimulator sim(5000 + instance, 0.35);
    const Configuration root = synthetic_configuration(n);
    const std::vector<Ranked> expected = exhaustive_top(sim, kind, root, 3, {}, DropPolicy::finite);
    for (SearchMode mode : {SearchMode::paper, SearchMode::best})
      for (bool use_cache : {false, true}) {
        PlannerSettings settings;
        settings.mode = mode;
        settings.cost = kind;
        settings.top_k = 3;
        settings.use_cache = use_cache;
        settings.drops = DropPolicy::finite;
        const Plan plan = plan_with(sim, root, settings, 1 + instance % 2);
        SCOPED_TRACE("instance " + std::to_string(instance) + " mode " + std::string(to_string(mode)) +
                     (use_cache ? " cache on" : " cache off"));
        expect_exhaustive_ranking(plan, expected);
        for (std::size_t r = 0; r < plan.ranked.size(); ++r) {
          std::size_t fell = 0;
          for (const auto& step : plan.ranked[r].steps) fell += step.outcome.dropped.size();
          // Every object is taken out by the robot or fell out, exactly once.
          EXPECT_EQ(plan.ranked[r].order.size() + fell, static_cast<std::size_t>(n));
          plans_with_drops += fell > 0;
          emptied_by_a_drop += plan.ranked[r].steps.back().simulated;
        }
        expect_adds_up(plan.statistics, n);
      }
  }
  // The instances exercise what they test: orders with falls rank, some ending in one.
  EXPECT_GT(plans_with_drops, 200);
  EXPECT_GT(emptied_by_a_drop, 20);
}

// An event cost prices each object a step drops or lets fall (PlannerSettings::event_cost) on top
// of its displacement cost; it only adds, so the bound still never cuts an order of the top K,
// whether drops are finite or infinite, with or without the cache, on one or two simulators.
TEST(Planner, WithAnEventCostBothModesFindTheExhaustiveTopThree) {
  int reordered = 0, priced = 0;
  for (int instance = 0; instance < 120; ++instance) {
    const int n = 3 + instance % 4;
    const CostKind kind = instance % 3 == 2 ? CostKind::path_length : CostKind::weighted_swept_volume;
    const DropPolicy drops = instance % 2 ? DropPolicy::finite : DropPolicy::infinite;
    const double event_cost = 0.5 + instance % 3;
    const SyntheticSimulator sim(12000 + instance, 0.3);
    const Configuration root = synthetic_configuration(n);
    std::vector<Ranked> expected;
    enumerate(sim, kind, root, 0, {}, expected, {}, drops, std::numeric_limits<int>::max(), {}, event_cost);
    std::sort(expected.begin(), expected.end());
    if (expected.size() > 3) expected.resize(3);
    const std::vector<Ranked> without = exhaustive_top(sim, kind, root, 1, {}, drops);
    reordered += !expected.empty() && !without.empty() && expected.front().order != without.front().order;
    for (SearchMode mode : {SearchMode::paper, SearchMode::best})
      for (bool use_cache : {false, true}) {
        PlannerSettings settings;
        settings.mode = mode;
        settings.cost = kind;
        settings.top_k = 3;
        settings.use_cache = use_cache;
        settings.drops = drops;
        settings.event_cost = event_cost;
        const Plan plan = plan_with(sim, root, settings, 1 + instance % 2);
        SCOPED_TRACE("instance " + std::to_string(instance) + " mode " + std::string(to_string(mode)) +
                     (use_cache ? " cache on" : " cache off"));
        expect_exhaustive_ranking(plan, expected);
        expect_adds_up(plan.statistics, n);
        for (const auto& sequence : plan.ranked)
          for (const auto& step : sequence.steps) priced += step.simulated && step.cost > step.outcome.cost(kind);
      }
  }
  // The instances exercise what they test: steps carry the price, and it changes the best order.
  EXPECT_GT(priced, 100);
  EXPECT_GT(reordered, 10);
}

// --depth d: the search ranks the first d removals, the rest at the admissible bound (k − 1 for
// k objects left under a volume cost in mode best; 0 otherwise), exactly as enumerating every
// prefix of d steps ranks them; with d at least the pile's size it is the whole search.
TEST(Planner, ALookaheadRanksTheExhaustiveBestPrefixesOfItsDepth) {
  int cut_at_the_horizon = 0;
  for (int instance = 0; instance < 120; ++instance) {
    const int n = 3 + instance % 4;
    const int depth = 1 + instance % 3;
    const CostKind kind = instance % 4 == 3 ? CostKind::path_length : CostKind::weighted_swept_volume;
    const DropPolicy drops = instance % 2 ? DropPolicy::finite : DropPolicy::infinite;
    const SyntheticSimulator sim(9000 + instance, 0.3);
    const Configuration root = synthetic_configuration(n);
    for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
      const bool volume_bound = mode == SearchMode::best && is_volume_cost(kind);
      const auto rest_bound = [&](std::size_t k) { return volume_bound && k > 0 ? k - 1.0 : 0.0; };
      std::vector<Ranked> expected;
      enumerate(sim, kind, root, 0, {}, expected, {}, drops, depth, rest_bound);
      std::sort(expected.begin(), expected.end());
      if (expected.size() > 2) expected.resize(2);
      PlannerSettings settings;
      settings.mode = mode;
      settings.cost = kind;
      settings.drops = drops;
      settings.horizon = depth;
      const Plan plan = plan_with(sim, root, settings, 1 + instance % 2);
      SCOPED_TRACE("instance " + std::to_string(instance) + " depth " + std::to_string(depth) + " mode " +
                   std::string(to_string(mode)));
      ASSERT_EQ(plan.ranked.size(), expected.size());
      for (std::size_t r = 0; r < expected.size(); ++r) {
        EXPECT_EQ(plan.ranked[r].order, expected[r].order);
        EXPECT_DOUBLE_EQ(plan.ranked[r].cost, expected[r].cost);
      }
      expect_adds_up(plan.statistics, n);
      cut_at_the_horizon += plan.statistics.beyond_horizon > 0;
    }
  }
  EXPECT_GT(cut_at_the_horizon, 100);  // the instances reach the horizon, and count what is below it
}

TEST(Planner, ALookaheadAsDeepAsThePileIsTheWholeSearch) {
  for (int instance = 0; instance < 40; ++instance) {
    const int n = 3 + instance % 4;
    const SyntheticSimulator sim(9500 + instance, 0.3);
    const Configuration root = synthetic_configuration(n);
    PlannerSettings whole;
    whole.drops = DropPolicy::finite;
    PlannerSettings deep = whole;
    deep.horizon = n;
    SCOPED_TRACE("instance " + std::to_string(instance));
    const Plan a = plan_with(sim, root, whole, 1), b = plan_with(sim, root, deep, 1);
    expect_same_ranking(b, a);
    EXPECT_EQ(b.statistics.beyond_horizon, 0);
  }
}

TEST(Planner, RobustPlanningFindsTheExhaustiveTopTwoOfTheSampleMeans) {
  // Each node's cost is the mean over 3 samples (synthetic: costs hash the perturbed poses), so
  // the bound and the cache must work on that statistic for the plan to stay exact.
  int cache_hits = 0;
  for (int instance = 0; instance < 40; ++instance) {
    const SyntheticSimulator synthetic(7000 + instance, 0.05);
    const SamplingSimulator sim(synthetic);
    SamplingSettings sampling;
    sampling.samples = 3;
    sampling.noise = {0.003, 0.02};
    sampling.seed = instance;
    const Configuration root = synthetic_configuration(3 + instance % 3);
    const auto expected = exhaustive_top(sim, CostKind::weighted_swept_volume, root, 2, sampling);
    PlannerSettings settings;
    settings.sampling = sampling;
    const Plan plan = plan_with(sim, root, settings, 2);
    SCOPED_TRACE("instance " + std::to_string(instance));
    ASSERT_EQ(plan.ranked.size(), expected.size());
    for (std::size_t r = 0; r < expected.size(); ++r) {
      EXPECT_EQ(plan.ranked[r].order, expected[r].order);
      EXPECT_DOUBLE_EQ(plan.ranked[r].cost, expected[r].cost);
    }
    cache_hits += plan.statistics.known_subtree > 0;
  }
  // The cache was exercised on the statistic: some instances reach a configuration twice
  // (calm steps in either order) and reuse it, and every plan above is still the exhaustive
  // one, so no reuse changed a result. How many instances hit depends on the noise draws: the
  // count once read here (2) is not pinned.
  EXPECT_GE(cache_hits, 1);
}

// Synthetic: every step costs exactly 1, but a job with a finite budget up to 1 + 10⁻⁶ reports
// exceeds_budget at its budget — a worker whose running cost passes the budget by its own
// rounding, more than the slack the search gives every budget.
class BudgetAtTheEdgeSimulator final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    o.costs.weighted_swept_volume = 1;
    if (std::isfinite(job.budget) && job.budget <= 1 + 1e-6) {
      o.status = OutcomeStatus::exceeds_budget;
      o.costs.weighted_swept_volume = job.budget;
    }
    return o;
  }
};

// Every finite removal order with its cost in whole steps of `r`: each step's cost rounded to
// the nearest step (at least 1 for a volume cost), summed as integers.
void enumerate_rounded(const Simulator& sim, const Configuration& c, long steps, std::vector<int> order, double r,
                       std::vector<Ranked>& out) {
  if (c.objects.size() == 1) {
    order.push_back(c.objects[0]);
    out.push_back({r * static_cast<double>(steps), order});
    return;
  }
  for (int active : c.objects) {
    const Outcome o = removal(sim, c, active);
    if (has_infinite_cost(o.status)) continue;
    const double cost = o.cost(CostKind::weighted_swept_volume);
    const long n = std::max(std::lround(cost / r), std::lround(std::ceil(1 / r - 1e-9)));
    std::vector<int> next = order;
    next.push_back(active);
    enumerate_rounded(sim, o.child, steps + n, next, r, out);
  }
}

TEST(Planner, WithAResolutionTheSearchIsExactOnTheRoundedCostsAndTiesGoToTheObjectOrder) {
  const double r = 0.5;  // coarse, so that many orders tie
  int differs_from_exact = 0;
  for (int instance = 0; instance < 100; ++instance) {
    const int n = 3 + instance % 3;
    const SyntheticSimulator sim(5000 + instance);
    const Configuration root = synthetic_configuration(n);
    std::vector<Ranked> expected;
    enumerate_rounded(sim, root, 0, {}, r, expected);
    std::sort(expected.begin(), expected.end());
    if (expected.size() > 2) expected.resize(2);
    for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
      PlannerSettings settings;
      settings.mode = mode;
      settings.resolution = r;
      const Plan plan = plan_with(sim, root, settings, 2);
      SCOPED_TRACE("instance " + std::to_string(instance) + " mode " + std::string(to_string(mode)));
      ASSERT_EQ(plan.ranked.size(), expected.size());
      for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(plan.ranked[k].cost, expected[k].cost);
        EXPECT_EQ(plan.ranked[k].order, expected[k].order);
      }
      expect_adds_up(plan.statistics, n);
    }
    PlannerSettings exact;
    const Plan plain = plan_with(sim, root, exact, 1);
    differs_from_exact += !expected.empty() && !plain.ranked.empty() && plain.ranked[0].order != expected[0].order;
  }
  EXPECT_GT(differs_from_exact, 10);  // the rounding decides: ties broken by order, not by the fourth decimal
}

TEST(Planner, ABudgetExceededOnlyByRoundingIsSimulatedToTheEndOnce) {
  // Every order ties at n − 1. Before the fix the planner asked for the same budgeted job again
  // and again, forever (seen on logistics scene 1, where every step costs 1.0000).
  const BudgetAtTheEdgeSimulator sim;
  const Plan plan = plan_with(sim, synthetic_configuration(4), PlannerSettings{}, 2);
  ASSERT_EQ(plan.ranked.size(), 2u);
  EXPECT_EQ(plan.ranked[0].cost, 3.0);
  EXPECT_EQ(plan.ranked[0].order, (std::vector<int>{0, 1, 2, 3}));  // ties: lexicographic
  EXPECT_EQ(plan.ranked[1].order, (std::vector<int>{0, 1, 3, 2}));
  expect_adds_up(plan.statistics, 4);
  EXPECT_LE(plan.statistics.simulations_run, 2 * full_tree_size(4));
}

// Synthetic: as on a wall of cartons that do not move, each object's removal costs its own
// value near 1 whatever the order, so orders of the same objects tie up to the rounding of
// their sums (wall8's 7.0015 = 1.0004 + 1.0011 + 5 · 1). A job honours its budget as a worker
// does. Every removal shifts the rest by a little that depends on the order, so that no two
// paths reach bit-identical configurations.
class TiesByRoundingSimulator final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    for (Pose& p : o.child.poses) p.position.x() = p.position.x() * (1 + 1e-9) + 1e-9 * (job.active + 1);
    o.costs.weighted_swept_volume = 1 + std::sqrt(2.0) * 1e-4 * (job.active % 3);
    if (o.costs.weighted_swept_volume > job.budget) o.status = OutcomeStatus::exceeds_budget;
    std::vector<double> key{static_cast<double>(job.active)};
    append_exact(key, job.configuration);
    const std::lock_guard<std::mutex> lock(mutex_);
    ++ran_[key];
    if (o.status == OutcomeStatus::ok) ++ran_to_the_end_[key];
    return o;
  }
  int most_runs_of_one_removal() const { return most(ran_); }
  int most_runs_to_the_end_of_one_removal() const { return most(ran_to_the_end_); }

 private:
  static int most(const std::map<std::vector<double>, int>& runs) {
    int m = 0;
    for (const auto& [key, n] : runs) m = std::max(m, n);
    return m;
  }
  mutable std::mutex mutex_;
  mutable std::map<std::vector<double>, int> ran_, ran_to_the_end_;
};

TEST(Planner, ARemovalThatTiesWithTheKthBestUpToARoundingIsSimulatedOnce) {
  // A budget passed by a rounding stops a simulation that the cut then does not take, and it is
  // asked for again without a budget: one job time more on the search's path. On one simulator
  // every budget has a slack for that. On a farm, speculation asked for the removal before the
  // K-th best was known, and its outcome, which passes today's budget, is kept as it is (these
  // were 14 of wall8's 21 job times on 64 workers).
  const Configuration root = synthetic_configuration(6);
  const TiesByRoundingSimulator alone;
  const Plan reference = plan_with(alone, root, PlannerSettings{}, 1);
  EXPECT_EQ(alone.most_runs_of_one_removal(), 1);
  const TiesByRoundingSimulator sim;
  expect_same_ranking(plan_on_virtual_farm(sim, root, {64, 2, 0, 0.02}), reference);
  EXPECT_EQ(sim.most_runs_to_the_end_of_one_removal(), 1);
}

TEST(Planner, WithAGapTheSearchGoesDownAStepCloseEnoughToTheLeastOneCanCostWithoutWaitingForItsSiblings) {
  // Every removal costs 1 to 1.0003, the least a step of a volume cost is 1: within a 1 % gap,
  // the first child of each node is close enough, so that the search need not know its siblings
  // to go down (block20's first sequence took every sibling of 19 levels: 211 simulations). The
  // first sequence then proves the gap: one simulated node per level.
  for (int objects : {5, 8}) {
    SCOPED_TRACE(std::to_string(objects) + " objects");
    const Configuration root = synthetic_configuration(objects);
    const TiesByRoundingSimulator sim;
    PlannerSettings settings;
    settings.gap = 0.01;
    double virtual_end = 0;
    const Plan plan = plan_on_virtual_farm(sim, root, {1, 2, 0, 0.02}, settings, &virtual_end);
    EXPECT_EQ(plan.status, PlanStatus::gap_reached);
    EXPECT_EQ(plan.statistics.simulated, objects - 1);
    ASSERT_EQ(plan.ranked.size(), 1u);
    EXPECT_LE(plan.gap(), 0.01);
    // On one lane, the siblings asked for wait behind the deeper nodes the search asks next.
    EXPECT_LE(plan.wall_time, 0.02 * (objects - 1) + 1e-9);
  }
}

// Synthetic: as in a wall reached from +x, a removal is blocked while another object stands
// further along +x (in front of it); an object in front costs 1 to take out.
class BlockedFromBehindSimulator final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    o.costs.weighted_swept_volume = 1;
    const auto at = std::find(job.configuration.objects.begin(), job.configuration.objects.end(), job.active) -
                    job.configuration.objects.begin();
    const double x = job.configuration.poses[static_cast<std::size_t>(at)].position.x();
    for (const Pose& p : job.configuration.poses)
      if (p.position.x() > x) o.status = OutcomeStatus::gripper_blocked;
    return o;
  }
};

TEST(Planner, WithAGapTheChildrenAreAskedForFrontRowFirstAndOnlyAsSimulatorsAreFree) {
  // The object order starts at the back (x = 0, reached from +x): asked in that order, every
  // node's blocked removals come first, and on one simulator 5 + 4 + … job times pass before the
  // first sequence. The rule of thumb asks for the front row first, and a child is asked for
  // only when a simulator is free: one job per level.
  const int objects = 6;
  Scene scene;
  scene.access.direction = Eigen::Vector3d::UnitX();
  for (int i = 0; i < objects; ++i)
    scene.objects.push_back({"o" + std::to_string(i), BoxShape{Eigen::Vector3d::Constant(0.4)}, 1, {}, 0.6});
  const Configuration root = synthetic_configuration(objects);  // object i at x = 0.5 i
  const BlockedFromBehindSimulator sim;
  VirtualFarmDispatcher farm(sim, {1, 2, 0, 0.02});
  PlannerSettings settings;
  settings.gap = 0.01;
  settings.clock = [&farm] { return farm.now(); };
  const Plan plan = Planner(scene, farm, settings).plan(root);
  ASSERT_EQ(plan.ranked.size(), 1u);
  EXPECT_EQ(plan.ranked[0].order, (std::vector<int>{5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(plan.status, PlanStatus::gap_reached);
  EXPECT_EQ(plan.statistics.simulations_run, objects - 1);
  EXPECT_NEAR(plan.wall_time, 0.02 * (objects - 1), 1e-9);
}

// Counts, for a farm's search, the jobs run and each exact removal's jobs (asked with a live
// budget: not the search's own repeats without one).
class CountingSimulator final : public Simulator {
 public:
  explicit CountingSimulator(const Simulator& inner) : inner_(inner) {}
  Outcome simulate(const Job& job) const override {
    std::vector<double> key{static_cast<double>(job.active)};
    append_exact(key, job.configuration);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (job.live_bounds) most_ = std::max(most_, ++asked_[key]);
    }
    return inner_.simulate(job);
  }
  Outcome settle(const Configuration& c) const override { return inner_.settle(c); }
  int most_jobs_for_one_removal() const { return most_; }

 private:
  const Simulator& inner_;
  mutable std::mutex mutex_;
  mutable std::map<std::vector<double>, int> asked_;
  mutable int most_ = 0;
};

TEST(Planner, OnAFarmSpeculationAsksNeitherForWhatTheSearchAskedNorForWhatItsCacheWillAnswer) {
  // A farm of 64 workers on piles whose orders reach nearly the same configurations (a then b,
  // b then a: within the cache's tolerance, not to the bit). Speculation must not ask again for
  // the children of a node the search is expanding itself, must not ask for a removal that a
  // similar one, below a node the search visits first, will answer from the cache, and must not
  // take the lanes the search's own next requests need.
  for (int objects : {5, 6}) {
    SCOPED_TRACE(std::to_string(objects) + " objects");
    const Configuration root = synthetic_configuration(objects);
    const TiesByRoundingSimulator physics;
    const Plan reference = plan_with(physics, root, PlannerSettings{}, 1);
    const CountingSimulator sim(physics);
    const Plan plan = plan_on_virtual_farm(sim, root, {64, 2, 0, 0.02});
    expect_same_ranking(plan, reference);
    EXPECT_EQ(sim.most_jobs_for_one_removal(), 1);
    const auto used = plan.statistics.simulations_run - plan.statistics.simulations_unnecessary;
    EXPECT_EQ(used, reference.statistics.simulations_run);
    // Jobs run per job used: 1.27 and 1.13 here; 2.19 and 1.49 when speculation asked for the
    // similar removals too. The virtual farm's order of events is its clock's, so these are exact.
    EXPECT_LE(static_cast<double>(plan.statistics.simulations_run), 1.4 * static_cast<double>(used));
    // No plan can take less than one job time per simulated removal of a sequence (a child is
    // its parent's outcome), and this one takes no more: the search's own requests go before
    // speculation on outcomes that arrive together (6 job times for 6 objects when they did not).
    EXPECT_NEAR(plan.wall_time, 0.02 * (objects - 1), 1e-9);
  }
}

TEST(Planner, TheTreeHoldsEveryNodeReachedWithItsParentFirstAndTheBestPath) {
  for (int instance = 0; instance < 20; ++instance) {
    const SyntheticSimulator sim(3000 + instance);
    const Plan plan = plan_with(sim, synthetic_configuration(4 + instance % 2), PlannerSettings{}, 1);
    if (plan.ranked.empty()) continue;
    std::set<std::vector<int>> seen{{}};
    for (const auto& n : plan.tree) {
      ASSERT_FALSE(n.path.empty());
      EXPECT_TRUE(seen.count(std::vector<int>(n.path.begin(), n.path.end() - 1))) << "parent after child";
      EXPECT_TRUE(seen.insert(n.path).second) << "node twice";
    }
    const auto& best = plan.ranked[0].order;
    for (std::size_t depth = 1; depth <= best.size(); ++depth) {
      const std::vector<int> prefix(best.begin(), best.begin() + depth);
      const auto it =
          std::find_if(plan.tree.begin(), plan.tree.end(), [&](const TreeNode& n) { return n.path == prefix; });
      ASSERT_NE(it, plan.tree.end()) << "best path node missing at depth " << depth;
      EXPECT_EQ(it->outcome, depth == best.size() ? "last" : it->outcome == "cached" ? "cached" : "simulated");
    }
  }
}

TEST(Planner, InModeBestEveryNodesChildrenAreVisitedCheapestFirstInObjectOrderAmongEquals) {
  // The search goes down before it knows every child once the cheapest so far costs the least a
  // step can: never before a cheaper sibling, or one as cheap earlier in object order, is known.
  // The children it went down to (simulated or cached) are in the tree in visiting order.
  int instances_with_ties = 0;
  for (int instance = 0; instance < 60; ++instance) {
    const SyntheticSimulator sim(7000 + instance);
    PlannerSettings settings;
    settings.resolution = instance % 2 ? 0.5 : 0;  // coarse: many steps cost exactly 1, the least
    const Plan plan = plan_with(sim, synthetic_configuration(4 + instance % 3), settings, 2);
    std::map<std::vector<int>, std::vector<std::pair<double, int>>> visited;  // parent → (cost, object)
    for (const auto& n : plan.tree)
      if (n.outcome == "simulated" || n.outcome == "cached")
        visited[std::vector<int>(n.path.begin(), n.path.end() - 1)].emplace_back(n.cost, n.path.back());
    for (const auto& [parent, children] : visited) {
      SCOPED_TRACE("instance " + std::to_string(instance));
      EXPECT_TRUE(std::is_sorted(children.begin(), children.end()));
      for (std::size_t i = 1; i < children.size(); ++i) instances_with_ties += children[i].first == children[0].first;
    }
  }
  EXPECT_GT(instances_with_ties, 10);  // equal costs, the object order decides
}

TEST(Planner, TheReportsTreeIsCappedAndTheSearchIsNot) {
  // A cap of 10 nodes keeps the first 10 the search reached and counts the rest; the plan is the
  // uncapped one's.
  const SyntheticSimulator sim(3001);
  const Plan whole = plan_with(sim, synthetic_configuration(5), PlannerSettings{}, 1);
  PlannerSettings capped_settings;
  capped_settings.max_tree_nodes = 10;
  const Plan capped = plan_with(sim, synthetic_configuration(5), capped_settings, 1);
  ASSERT_GT(whole.tree.size(), 10u);
  EXPECT_EQ(whole.tree_nodes_left_out, 0);
  ASSERT_EQ(capped.tree.size(), 10u);
  EXPECT_EQ(capped.tree_nodes_left_out, static_cast<std::int64_t>(whole.tree.size()) - 10);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(capped.tree[i].path, whole.tree[i].path);
  ASSERT_EQ(capped.ranked.size(), whole.ranked.size());
  for (std::size_t r = 0; r < whole.ranked.size(); ++r) EXPECT_EQ(capped.ranked[r].order, whole.ranked[r].order);
}

TEST(Planner, TopKMatchesExhaustiveTopK) {
  for (int instance = 0; instance < 20; ++instance) {
    const SyntheticSimulator sim(5000 + instance, 0.05);
    const Configuration root = synthetic_configuration(5);
    const auto expected = exhaustive_top(sim, CostKind::weighted_swept_volume, root, 5);
    PlannerSettings settings;
    settings.top_k = 5;
    const Plan plan = plan_with(sim, root, settings, 1);
    ASSERT_EQ(plan.ranked.size(), expected.size());
    for (std::size_t r = 0; r < expected.size(); ++r) EXPECT_EQ(plan.ranked[r].order, expected[r].order) << r;
  }
}

TEST(Planner, ThePlanDoesNotDependOnTheNumberOfSimulators) {
  for (int instance = 0; instance < 30; ++instance) {
    const int n = 4 + instance % 3;
    const SyntheticSimulator sim(9000 + instance);
    const Configuration root = synthetic_configuration(n);
    for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
      PlannerSettings settings;
      settings.mode = mode;
      const Plan one = plan_with(sim, root, settings, 1);
      for (int threads : {2, 4, 64}) {
        const Plan many = plan_with(sim, root, settings, threads);
        SCOPED_TRACE("instance " + std::to_string(instance) + " threads " + std::to_string(threads));
        expect_same_ranking(many, one);
        EXPECT_EQ(many.statistics.simulated, one.statistics.simulated);
        // Significant movement among the nodes kept: not how far a cut node's simulation ran.
        EXPECT_EQ(many.statistics.significant, one.statistics.significant);
        expect_adds_up(many.statistics, n);
      }
    }
  }
}

// The virtual farm (common/search/virtual_farm_dispatcher.h) changes when outcomes arrive, never
// what they are: run to the end, any number of virtual workers gives the same plan, in less
// virtual time the more there are, and a time limit counts virtual seconds.
TEST(Planner, OnAVirtualFarmThePlanIsTheSameForAnyNumberOfWorkersAndTimeIsVirtual) {
  const SyntheticSimulator sim(4242, 0.1);
  const Configuration root = synthetic_configuration(6);
  const Plan reference = plan_with(sim, root, PlannerSettings{}, 1);
  double one_worker = 0;
  for (int lanes : {1, 8, 64}) {
    SCOPED_TRACE(std::to_string(lanes) + " virtual workers");
    double virtual_end = 0;
    const Plan plan = plan_on_virtual_farm(sim, root, {lanes, 2, 0.001, 0.1}, {}, &virtual_end);
    expect_same_ranking(plan, reference);
    // Every job takes 0.101 virtual seconds, and with one worker they run one after another.
    EXPECT_NEAR(plan.wall_time, virtual_end, 1e-9);
    if (lanes == 1) {
      one_worker = plan.wall_time;
      EXPECT_NEAR(plan.wall_time, 0.101 * static_cast<double>(plan.statistics.simulations_run), 1e-6);
    } else {
      EXPECT_LT(plan.wall_time, one_worker / 2);
    }
  }
  // 3 virtual seconds of 1 s jobs on one worker: three outcomes, then the stop.
  PlannerSettings settings;
  settings.time_limit = 3;
  const Plan stopped = plan_on_virtual_farm(sim, root, {1, 2, 0, 1}, settings);
  EXPECT_EQ(stopped.status, PlanStatus::time_limit);
  EXPECT_NEAR(stopped.wall_time, 3.0, 0.1 + 1e-9);  // checked every 0.1 virtual s
  EXPECT_LE(stopped.statistics.simulations_run - stopped.statistics.simulations_unnecessary, 3);
}

TEST(Planner, TheBoundPrunesMoreThanThePapersRule) {
  // Not a speed assertion: the admissible bound can only cut branches the paper's rule keeps,
  // so over many instances mode best needs no more simulations in total.
  std::int64_t paper = 0, best = 0;
  for (int instance = 0; instance < 20; ++instance) {
    const SyntheticSimulator sim(700 + instance);
    const Configuration root = synthetic_configuration(6);
    PlannerSettings settings;
    settings.mode = SearchMode::paper;
    paper += plan_with(sim, root, settings, 1).statistics.simulated;
    settings.mode = SearchMode::best;
    best += plan_with(sim, root, settings, 1).statistics.simulated;
  }
  EXPECT_LT(best, paper);
}

// Synthetic: each failure reason is tied to a pair of objects, so which reason cuts a node is
// known without simulating. Removing 0 while 1 is there: active_moved; 2 while 3 is there:
// out_of_workspace; 3 while 0 is there: planning_failure. Every other step costs 1 + active/10.
class FailureByObjectSimulator final : public SettlesAsGiven {
 public:
  static OutcomeStatus status_of(const std::vector<int>& objects, int active) {
    const auto has = [&](int o) { return std::find(objects.begin(), objects.end(), o) != objects.end(); };
    if (active == 0 && has(1)) return OutcomeStatus::active_moved;
    if (active == 2 && has(3)) return OutcomeStatus::out_of_workspace;
    if (active == 3 && has(0)) return OutcomeStatus::planning_failure;
    return OutcomeStatus::ok;
  }
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    o.status = status_of(job.configuration.objects, job.active);
    o.costs.weighted_swept_volume = 1 + job.active / 10.0;
    return o;
  }
};

// Walks the whole tree: every node below a failed one counts under that failure's reason.
void count_by_reason(const std::vector<int>& objects, std::map<OutcomeStatus, std::int64_t>& below,
                     std::int64_t& simulated) {
  if (objects.size() < 2) return;
  for (int active : objects) {
    ++simulated;
    std::vector<int> rest;
    for (int o : objects)
      if (o != active) rest.push_back(o);
    const OutcomeStatus status = FailureByObjectSimulator::status_of(objects, active);
    if (status != OutcomeStatus::ok)
      below[status] += full_tree_size(static_cast<int>(rest.size())) - 1;
    else
      count_by_reason(rest, below, simulated);
  }
}

TEST(Planner, EachPrunedNodeIsCountedUnderTheReasonThatCutIt) {
  // top_k above the number of sequences and no cache: nothing is cut by the bound or reused, so
  // every node is simulated or below a failure, and the enumeration gives each count exactly.
  const FailureByObjectSimulator sim;
  const Configuration root = synthetic_configuration(5);
  std::map<OutcomeStatus, std::int64_t> below;
  std::int64_t simulated = 0;
  count_by_reason(root.objects, below, simulated);
  ASSERT_GT(below[OutcomeStatus::active_moved], 0);
  ASSERT_GT(below[OutcomeStatus::out_of_workspace], 0);
  ASSERT_GT(below[OutcomeStatus::planning_failure], 0);
  ASSERT_NE(below[OutcomeStatus::active_moved], below[OutcomeStatus::out_of_workspace]);
  for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
    PlannerSettings settings;
    settings.mode = mode;
    settings.top_k = 1000;
    settings.use_cache = false;
    const SearchStatistics s = plan_with(sim, root, settings, 2).statistics;
    SCOPED_TRACE(to_string(mode));
    EXPECT_EQ(s.simulated, simulated);
    EXPECT_EQ(s.active_moved, below[OutcomeStatus::active_moved]);
    EXPECT_EQ(s.out_of_workspace, below[OutcomeStatus::out_of_workspace]);
    EXPECT_EQ(s.planning_failure, below[OutcomeStatus::planning_failure]);
    EXPECT_EQ(s.bound, 0);
    EXPECT_EQ(s.known_subtree, 0);
    EXPECT_EQ(s.other_failure, 0);
    expect_adds_up(s, 5);
  }
}

// The certificate of a stopped search, against the exhaustive optimum: the lower bound never
// exceeds it, the best found is never below it, and every node is accounted for.
void expect_valid_certificate(const Plan& plan, const std::vector<Ranked>& exhaustive, int objects) {
  const double optimum = exhaustive.empty() ? INFINITY : exhaustive[0].cost;
  EXPECT_LE(plan.lower_bound, optimum * (1 + 1e-12));
  if (!plan.ranked.empty()) {
    EXPECT_GE(plan.ranked[0].cost, optimum);
  }
  if (plan.status == PlanStatus::optimal && !plan.ranked.empty()) {
    EXPECT_EQ(plan.ranked[0].cost, optimum);
    EXPECT_EQ(plan.gap(), 0);
  }
  EXPECT_EQ(plan.statistics.nodes_accounted(), full_tree_size(objects));
}

TEST(Planner, AGapStopsTheSearchEarlyWithAValidCertificate) {
  // 5 %: stop once the best sequence is within 5 % of the proven lower bound.
  std::int64_t exact_simulations = 0, gap_simulations = 0;
  int stopped_by_gap = 0;
  for (int instance = 0; instance < 60; ++instance) {
    const SyntheticSimulator sim(4000 + instance, 0.05);
    const Configuration root = synthetic_configuration(6);
    const auto exhaustive = exhaustive_top(sim, CostKind::weighted_swept_volume, root, 1);
    PlannerSettings settings;
    settings.top_k = 1;
    exact_simulations += plan_with(sim, root, settings, 1).statistics.simulated;
    settings.gap = 0.05;
    const Plan plan = plan_with(sim, root, settings, 1);
    SCOPED_TRACE("instance " + std::to_string(instance));
    expect_valid_certificate(plan, exhaustive, 6);
    gap_simulations += plan.statistics.simulated;
    if (plan.status == PlanStatus::gap_reached) {
      ++stopped_by_gap;
      EXPECT_LE(plan.gap(), 0.05);
      EXPECT_GT(plan.statistics.unexplored, 0);
    } else {
      EXPECT_EQ(plan.status, PlanStatus::optimal);
    }
  }
  EXPECT_GT(stopped_by_gap, 30);                  // the gap is what stopped most of them
  EXPECT_LT(gap_simulations, exact_simulations);  // and it saved simulations
}

TEST(Planner, EveryImprovementOfTheBestSequenceIsRecordedWithItsTime) {
  // The anytime curve: each entry cheaper than the one before, none earlier; the first is the
  // first sequence, the last the plan's best.
  int improved_more_than_once = 0;
  for (int instance = 0; instance < 40; ++instance) {
    const SyntheticSimulator sim(8000 + instance);
    PlannerSettings settings;
    settings.mode = instance % 2 ? SearchMode::paper : SearchMode::best;
    const Plan plan = plan_on_virtual_farm(sim, synthetic_configuration(5), {4, 2, 0, 0.02}, settings);
    SCOPED_TRACE("instance " + std::to_string(instance));
    if (plan.ranked.empty()) {
      EXPECT_TRUE(plan.improvements.empty());
      continue;
    }
    ASSERT_FALSE(plan.improvements.empty());
    EXPECT_EQ(plan.improvements.front().first, plan.time_to_first_sequence);
    EXPECT_EQ(plan.improvements.back().second, plan.ranked[0].cost);
    for (std::size_t i = 1; i < plan.improvements.size(); ++i) {
      EXPECT_GE(plan.improvements[i].first, plan.improvements[i - 1].first);
      EXPECT_LT(plan.improvements[i].second, plan.improvements[i - 1].second);
    }
    improved_more_than_once += plan.improvements.size() > 1;
  }
  EXPECT_GT(improved_more_than_once, 5);
}

TEST(Planner, ATimeLimitStopsTheSearchAndSaysSo) {
  // A limit of 0 s: stopped at the first check, before any sequence, with the root's bound.
  const SyntheticSimulator sim(77);
  const Configuration root = synthetic_configuration(5);
  PlannerSettings settings;
  settings.time_limit = 0;
  const Plan plan = plan_with(sim, root, settings, 2);
  EXPECT_EQ(plan.status, PlanStatus::time_limit);
  expect_valid_certificate(plan, exhaustive_top(sim, CostKind::weighted_swept_volume, root, 1), 5);
  // Nothing was known yet but the bound itself: 5 objects leave 4 steps with passive objects,
  // each c_w ≥ 1. In mode paper there is no bound, so all it can prove is 0.
  EXPECT_EQ(plan.lower_bound, 4.0);
  settings.mode = SearchMode::paper;
  EXPECT_EQ(plan_with(sim, root, settings, 2).lower_bound, 0.0);
  EXPECT_GT(plan.statistics.unexplored, 0);
  // Stopped before any sequence: none is known, so the gap is unknown (infinite), not 0.
  EXPECT_TRUE(plan.ranked.empty());
  EXPECT_TRUE(std::isinf(plan.gap()));
}

TEST(Planner, AnInterruptStopsTheSearchWithTheBestSoFar) {
  int interrupted = 0;
  for (int instance = 0; instance < 20; ++instance) {
    const SyntheticSimulator sim(6100 + instance, 0.05);
    const Configuration root = synthetic_configuration(6);
    std::atomic<bool> interrupt{false};
    PlannerSettings settings;
    settings.interrupt = &interrupt;
    ThreadPoolDispatcher dispatcher(sim, 2);
    const Scene scene;
    Planner planner(scene, dispatcher, settings);
    // As SIGINT would, once the search has a sequence and has simulated 40 nodes.
    planner.on_progress([&](const PlanProgress& p) {
      if (std::isfinite(p.best_cost) && p.simulated >= 40) interrupt = true;
    });
    const Plan plan = planner.plan(root);
    SCOPED_TRACE("instance " + std::to_string(instance));
    const auto exhaustive = exhaustive_top(sim, CostKind::weighted_swept_volume, root, 1);
    expect_valid_certificate(plan, exhaustive, 6);
    if (interrupt) {
      ++interrupted;
      EXPECT_EQ(plan.status, PlanStatus::interrupted);
      ASSERT_FALSE(plan.ranked.empty());
      ASSERT_FALSE(exhaustive.empty());
      // The best so far with a proven bound below it, and at most the true optimum.
      EXPECT_LE(plan.lower_bound, exhaustive.front().cost);
      EXPECT_GE(plan.ranked.front().cost, exhaustive.front().cost);
    } else {
      EXPECT_EQ(plan.status, PlanStatus::optimal);  // ended before the interrupt came
    }
  }
  // 6 objects have 1,237 nodes: most searches pass 40 simulations with a sequence known.
  EXPECT_GE(interrupted, 15) << "too few instances were interrupted for this test to say anything";
}

TEST(Planner, AWarmStartReusesEveryPreloadedOutcomeAndSimulatesTheRest) {
  // As a coordinator restarted from its log: the first run's first 15 used outcomes are
  // preloaded. The same search meets every one of them, takes each from the cache, and
  // simulates exactly the nodes the first run simulated beyond them.
  for (int instance = 0; instance < 20; ++instance) {
    const SyntheticSimulator sim(8100 + instance, 0.05);
    const Configuration root = synthetic_configuration(5);
    ThreadPoolDispatcher pool(sim, 1);
    const Scene scene;
    struct Logged {
      Configuration configuration;
      int active;
      Outcome outcome;
    };
    std::vector<Logged> log;
    Planner first(scene, pool, PlannerSettings{});
    first.on_outcome([&](const Configuration& c, int active, const Outcome& o) {
      if (log.size() < 15) log.push_back({c, active, o});
    });
    const Plan full = first.plan(root);
    Planner second(scene, pool, PlannerSettings{});
    for (const auto& e : log) second.preload(e.configuration, e.active, e.outcome);
    const Plan warm = second.plan(root);
    SCOPED_TRACE("instance " + std::to_string(instance));
    ASSERT_EQ(warm.ranked.size(), full.ranked.size());
    for (std::size_t r = 0; r < full.ranked.size(); ++r) EXPECT_EQ(warm.ranked[r].order, full.ranked[r].order);
    EXPECT_EQ(warm.statistics.warm_start_entries, static_cast<std::int64_t>(log.size()));
    EXPECT_EQ(warm.statistics.warm_start_reused, warm.statistics.warm_start_entries);
    EXPECT_EQ(warm.statistics.simulated + warm.statistics.warm_start_reused, full.statistics.simulated);
  }
}

TEST(Planner, NoFiniteSequenceGivesAnEmptyPlan) {
  const SyntheticSimulator sim(1, 1.0);  // every step fails
  const Plan plan = plan_with(sim, synthetic_configuration(4), PlannerSettings{}, 2);
  EXPECT_TRUE(plan.ranked.empty());
  expect_adds_up(plan.statistics, 4);
  EXPECT_EQ(plan.statistics.simulated, 4);  // the root's children fail: nothing below is tried
  // Nothing can be taken out, and each object says why.
  ASSERT_TRUE(plan.partial.has_value());
  EXPECT_TRUE(plan.partial->taken.order.empty());
  ASSERT_EQ(plan.partial->left.size(), 4u);
  for (const auto& l : plan.partial->left) EXPECT_TRUE(has_infinite_cost(l.status)) << l.object;
}

// The longest prefix of finite steps over every order, then the cheapest, then the least by
// object indices; and the outcome of removing each object left next. By enumeration, as above.
struct Prefix {
  std::vector<int> order;
  double cost = 0;
  Configuration end;  // the configuration it leaves
  bool better_than(const Prefix& o) const {
    if (order.size() != o.order.size()) return order.size() > o.order.size();
    return cost != o.cost ? cost < o.cost : order < o.order;
  }
};

void longest_prefix(const Simulator& sim, const Configuration& c, const Prefix& path, Prefix& best, bool& complete) {
  if (c.objects.size() == 1) {
    complete = true;
    return;
  }
  bool extended = false;
  for (int active : c.objects) {
    const Outcome o = removal(sim, c, active);
    if (has_infinite_cost(o.status)) continue;
    extended = true;
    Prefix next = path;
    next.order.push_back(active);
    next.cost += o.cost(CostKind::weighted_swept_volume);
    next.end = o.child;
    longest_prefix(sim, o.child, next, best, complete);
  }
  if (!extended && (best.end.objects.empty() || path.better_than(best))) best = path;
}

TEST(Planner, WithNoFiniteOrderThePlanTakesOutTheMostItCanAndSaysWhatStopsTheRest) {
  int instances = 0, taken_some = 0;
  for (int instance = 0; instance < 300 && instances < 40; ++instance) {
    const SyntheticSimulator sim(9100 + instance, 0.65);
    const Configuration root = synthetic_configuration(5);
    Prefix best, start;
    start.end = root;
    bool complete = false;
    longest_prefix(sim, root, start, best, complete);
    if (complete) continue;  // some order avoids every failure: ranked, not partial
    ++instances;
    taken_some += best.order.size() >= 2;
    SCOPED_TRACE("instance " + std::to_string(instance));
    for (const SearchMode mode : {SearchMode::best, SearchMode::paper})
      for (const int threads : {1, 3}) {
        PlannerSettings settings;
        settings.mode = mode;
        const Plan plan = plan_with(sim, root, settings, threads);
        ASSERT_TRUE(plan.ranked.empty());
        ASSERT_TRUE(plan.partial.has_value());
        EXPECT_EQ(plan.partial->taken.order, best.order);
        EXPECT_DOUBLE_EQ(plan.partial->taken.cost, best.cost);
        ASSERT_EQ(plan.partial->left.size(), best.end.objects.size());
        for (std::size_t i = 0; i < best.end.objects.size(); ++i) {
          EXPECT_EQ(plan.partial->left[i].object, best.end.objects[i]);
          EXPECT_EQ(plan.partial->left[i].status, removal(sim, best.end, best.end.objects[i]).status);
        }
      }
  }
  EXPECT_GE(instances, 20) << "too few instances without a finite order";
  EXPECT_GE(taken_some, 5) << "too few partial plans of two steps or more to tell orders apart";
}

// Synthetic: every removal moves each passive object `nudge` metres along x and costs
// 1 + active / 10; the configurations it was asked to remove from are kept.
class NudgingSimulator final : public SettlesAsGiven {
 public:
  explicit NudgingSimulator(double nudge) : nudge_(nudge) {}
  Outcome simulate(const Job& job) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      asked_.push_back(job.configuration);
    }
    Outcome o = removed(job);
    for (Pose& p : o.child.poses) p.position.x() += nudge_;
    o.costs.weighted_swept_volume = 1 + job.active / 10.0;
    return o;
  }
  std::vector<Configuration> asked() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return asked_;
  }

 private:
  double nudge_;
  mutable std::mutex mutex_;
  mutable std::vector<Configuration> asked_;
};

// Whether every pose of `c` is, to the bit, the root's pose of that object.
bool at_root_poses(const Configuration& c, const Configuration& root) {
  for (std::size_t i = 0; i < c.objects.size(); ++i) {
    const Pose& r = root.poses[static_cast<std::size_t>(c.objects[i])];  // synthetic: object i at poses[i]
    if (c.poses[i].position != r.position || !c.poses[i].orientation.coeffs().isApprox(r.orientation.coeffs(), 0))
      return false;
  }
  return true;
}

TEST(Planner, APredictedChildIsItsParentWithoutTheRemovedObjectWhenNothingMovedBeyondTheTolerance) {
  const Configuration root = synthetic_configuration(4);
  PlannerSettings settings;
  settings.predict_children = true;
  // 1 mm a removal, within the 5 mm tolerance: every removal is asked of the root's poses, to the bit.
  const NudgingSimulator within(0.001);
  plan_with(within, root, settings, 1);
  for (const Configuration& c : within.asked()) EXPECT_TRUE(at_root_poses(c, root));
  // 2 cm, beyond it: below the root's children, the poses the simulation ended with.
  const NudgingSimulator beyond(0.02);
  plan_with(beyond, root, settings, 1);
  const auto asked = beyond.asked();
  EXPECT_TRUE(std::any_of(asked.begin(), asked.end(), [&](const Configuration& c) { return !at_root_poses(c, root); }));
  // Without predicted children, 1 mm moves are kept as simulated.
  const NudgingSimulator kept(0.001);
  plan_with(kept, root, PlannerSettings{}, 1);
  const auto kept_asked = kept.asked();
  EXPECT_TRUE(std::any_of(kept_asked.begin(), kept_asked.end(),
                          [&](const Configuration& c) { return !at_root_poses(c, root); }));
}

// A child's configuration is its parent's outcome, so without prediction a proof of a pile of
// n objects takes at least n − 1 job times on any farm. Where nothing moves, the predicted
// children are the real ones, and a large farm can simulate every level at once.
TEST(Planner, PredictedChildrenLetALargeFarmProveAPileInFewerJobTimesThanItsDepth) {
  const NudgingSimulator still(0);
  const Configuration root = synthetic_configuration(6);
  const double job_time = 0.1, depth = 5;
  PlannerSettings settings;
  const Plan reference = plan_with(still, root, settings, 1);
  double without_prediction = 0, with_prediction = 0;
  const Plan plain = plan_on_virtual_farm(still, root, {256, 2, 0, job_time}, settings, &without_prediction);
  settings.predict_children = true;
  const Plan predicted = plan_on_virtual_farm(still, root, {256, 2, 0, job_time}, settings, &with_prediction);
  expect_same_ranking(plain, reference);
  expect_same_ranking(predicted, reference);
  EXPECT_GE(without_prediction, depth * job_time - 1e-9);
  EXPECT_LT(with_prediction, depth * job_time / 2);
}

// Where removals do move things (the synthetic simulator's 10 cm jumps in 60 % of steps),
// predicted children that were wrong are refuted and the plan is the enumeration's, on any
// number of workers.
TEST(Planner, WithPredictedChildrenThePlanIsTheExhaustiveOneOnAnyFarm) {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const SyntheticSimulator sim(seed, 0.1);
    const Configuration root = synthetic_configuration(6);
    const auto expected = exhaustive_top(sim, CostKind::weighted_swept_volume, root, 2);
    PlannerSettings settings;
    settings.predict_children = true;
    for (int lanes : {1, 8, 256}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(lanes) + " virtual workers");
      expect_exhaustive_ranking(plan_on_virtual_farm(sim, root, {lanes, 2, 0, 0.1}, settings), expected);
    }
  }
}

}  // namespace
}  // namespace sda
