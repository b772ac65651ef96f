// The baselines' rules on a paper scene's geometry, and greedy and the search on the synthetic
// simulator (no physics: these are tests of the choice, not of the mechanics).
#include "coordinator/policy/policy.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/scene/scene_loader.h"
#include "common/search/events.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/policy/rollout.h"
#include "coordinator/search/heuristic_orders.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

Scene paper_scene1() { return load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/logistics/scene1.yaml"); }

TEST(Policies, EveryPolicyReadsItsNameBothWays) {
  for (PolicyKind k :
       {PolicyKind::sda, PolicyKind::greedy, PolicyKind::top_first, PolicyKind::front_first, PolicyKind::random})
    EXPECT_EQ(parse_policy_kind(to_string(k)), k) << to_string(k);
  EXPECT_EQ(parse_policy_kind("top_first"), std::nullopt);  // the command line's names only
}

TEST(RulesOfThumb, TopFirstTakesTheTallCartonsFirst) {
  // Cartons 0 and 1 are 0.45 m tall, 2 and 3 0.25 m: the tall ones' tops are highest.
  const Scene scene = paper_scene1();
  EXPECT_EQ(top_first_order(scene, perceived_configuration(scene)), (std::vector<int>{0, 1, 2, 3}));
}

TEST(RulesOfThumb, FrontFirstTakesTheFrontRowThenTheBack) {
  // Access from -x: the front faces of 2 and 3 are at x 0.40, those of 0 and 1 at 0.75.
  const Scene scene = paper_scene1();
  EXPECT_EQ(front_first_order(scene, perceived_configuration(scene)), (std::vector<int>{2, 3, 0, 1}));
}

TEST(RulesOfThumb, RandomIsAPermutationFixedByItsSeed) {
  const Scene scene = paper_scene1();
  const Configuration c = perceived_configuration(scene);
  std::vector<int> a = random_order(c, 7);
  EXPECT_EQ(a, random_order(c, 7));
  bool another = false;
  for (std::uint64_t seed = 8; seed < 20 && !another; ++seed) another = random_order(c, seed) != a;
  EXPECT_TRUE(another);
  std::sort(a.begin(), a.end());
  EXPECT_EQ(a, c.objects);
}

struct Synthetic : ::testing::Test {
  SyntheticSimulator simulator{42, 0.1};
  ThreadPoolDispatcher dispatcher{simulator, 1};  // one thread: no speculation, counts that repeat
  Scene scene;  // the policies read only its objects' names and shapes through the configuration
  Configuration root = synthetic_configuration(5);
  PlannerSettings settings;
  Synthetic() {
    for (int i = 0; i < 5; ++i) scene.objects.push_back({"o" + std::to_string(i), BoxShape{}, 1, {}, 0.6});
  }
  double cost(const Configuration& c, int active) const {
    Job job;
    job.configuration = c;
    job.active = active;
    return simulator.simulate(job).cost(settings.cost);
  }
};

TEST_F(Synthetic, GreedyTakesTheCheapestRemovalFirst) {
  const auto greedy = make_policy(PolicyKind::greedy, {&scene, &dispatcher, settings, 0, true});
  const Decision d = greedy->decide(root, false);
  ASSERT_EQ(d.preference.size(), 5u);
  EXPECT_EQ(d.simulations, 5);
  for (std::size_t i = 1; i < d.preference.size(); ++i)
    EXPECT_LE(cost(root, d.preference[i - 1]), cost(root, d.preference[i]));
}

// With an event cost greedy ranks by cost plus the price of the step's events (the synthetic
// simulator moves objects 10 cm, and one moved down fell), and still predicts the cost alone.
TEST_F(Synthetic, WithAnEventCostGreedyRanksByCostPlusTheEventsPrice) {
  int reordered = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const SyntheticSimulator sim(seed, 0.1);
    ThreadPoolDispatcher one(sim, 1);
    PlannerSettings priced = settings;
    priced.event_cost = 3;
    const Decision d = make_policy(PolicyKind::greedy, {&scene, &one, priced, 0, true})->decide(root, false);
    const Decision plain = make_policy(PolicyKind::greedy, {&scene, &one, settings, 0, true})->decide(root, false);
    const auto ranked = [&](int object) {
      const Outcome& o = d.simulated.at(object);
      return o.cost(settings.cost) + (o.status == OutcomeStatus::ok ? 3.0 * count_events(root, o) : 0.0);
    };
    for (std::size_t i = 1; i < d.preference.size(); ++i)
      EXPECT_LE(ranked(d.preference[i - 1]), ranked(d.preference[i])) << "seed " << seed;
    for (const auto& [object, predicted] : d.predicted)
      EXPECT_EQ(predicted, d.simulated.at(object).cost(settings.cost));
    reordered += d.preference.front() != plain.preference.front();
  }
  EXPECT_GT(reordered, 0);  // the price changes some first choices
}

TEST_F(Synthetic, AGreedyRolloutIsCheapestAtEveryStep) {
  const auto greedy = make_policy(PolicyKind::greedy, {&scene, &dispatcher, settings, 0, true});
  const Rollout r = roll_out(*greedy, root, dispatcher, settings);
  ASSERT_TRUE(r.complete) << r.stopped;
  Configuration now = root;
  double total = 0;
  for (std::size_t s = 0; s + 1 < r.sequence.steps.size(); ++s) {
    const int chosen = r.sequence.order[s];
    for (int other : now.objects) EXPECT_LE(cost(now, chosen), cost(now, other)) << "step " << s;
    total += r.sequence.steps[s].cost;
    now = r.sequence.steps[s].outcome.child;
  }
  EXPECT_DOUBLE_EQ(r.sequence.cost, total);
}

TEST_F(Synthetic, TheSearchMovesFirstAlongItsBestSequence) {
  const auto sda = make_policy(PolicyKind::sda, {&scene, &dispatcher, settings, 0, true});
  const Decision d = sda->decide(root, true);
  Planner planner(scene, dispatcher, settings);
  const Plan plan = planner.plan(root);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(d.order, plan.ranked.front().order);
  EXPECT_EQ(d.preference.front(), plan.ranked.front().order.front());
  EXPECT_EQ(d.preference.size(), 5u);
}

TEST_F(Synthetic, DecidingAgainOnTheSamePerceptionReusesEveryOutcome) {
  const auto sda = make_policy(PolicyKind::sda, {&scene, &dispatcher, settings, 0, true});
  const Decision first = sda->decide(root, false);
  const Decision again = sda->decide(root, false);
  EXPECT_GT(first.simulations, 0);
  EXPECT_EQ(again.simulations, 0);  // the warm start holds every node the search needs
  EXPECT_GT(again.reused, 0);
  EXPECT_EQ(again.preference, first.preference);

  const auto cold = make_policy(PolicyKind::sda, {&scene, &dispatcher, settings, 0, false});
  cold->decide(root, false);
  EXPECT_EQ(cold->decide(root, false).simulations, first.simulations);
}

TEST_F(Synthetic, ASearchStoppedBeforeItKnewTheFirstRemovalsChoosesAsGreedyDoes) {
  // A time limit that ends the search at once leaves no sequence and no root child: the
  // choices must still come by simulated cost, never by object index.
  PlannerSettings hurried = settings;
  hurried.time_limit = 1e-9;
  const auto sda = make_policy(PolicyKind::sda, {&scene, &dispatcher, hurried, 0, true});
  const auto greedy = make_policy(PolicyKind::greedy, {&scene, &dispatcher, settings, 0, true});
  EXPECT_EQ(sda->decide(root, false).preference, greedy->decide(root, false).preference);
}

TEST(Policies, NamesReadBack) {
  for (PolicyKind k :
       {PolicyKind::sda, PolicyKind::greedy, PolicyKind::top_first, PolicyKind::front_first, PolicyKind::random})
    EXPECT_EQ(parse_policy_kind(to_string(k)), k);
  EXPECT_FALSE(parse_policy_kind("bottom-first"));
}

}  // namespace
}  // namespace sda
