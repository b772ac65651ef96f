// Closed-loop execution in a real MuJoCo world: the three-carton stack of scenes/examples.
#include "coordinator/execute/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

// A test double of a policy: always the same order, whatever it perceives.
class FixedOrder final : public Policy {
 public:
  explicit FixedOrder(std::vector<int> order) : order_(std::move(order)) {}
  Decision decide(const Configuration& perceived, bool) override {
    Decision d;
    for (int o : order_)
      if (std::find(perceived.objects.begin(), perceived.objects.end(), o) != perceived.objects.end())
        d.preference.push_back(o);
    d.order = d.preference;
    ++decisions;
    return d;
  }
  PolicyKind kind() const override { return PolicyKind::random; }
  int decisions = 0;

 private:
  std::vector<int> order_;
};

struct Stack : ::testing::Test {
  // bottom (0), middle (1), top (2): 0.30 m cartons stacked in a corner.
  Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  std::unique_ptr<EngineSimulator> world = make_simulator(EngineKind::mujoco, scene);
  Configuration truth = world->settle(perceived_configuration(scene)).child;
  ExecutionSettings settings;
  Stack() { settings.planner.engine = EngineKind::mujoco; }
};

TEST_F(Stack, TopDownEmptiesItWithoutAnEvent) {
  // Each carton is lifted off the one below: nothing is left on it to fall or tip.
  FixedOrder top_down({2, 1, 0});
  const Execution run = execute(scene, truth, *world, top_down, settings);
  ASSERT_TRUE(run.emptied) << run.message;
  ASSERT_EQ(run.steps.size(), 3u);
  EXPECT_EQ(run.steps[0].removed, 2);
  EXPECT_EQ(run.steps[1].removed, 1);
  EXPECT_EQ(run.steps[2].removed, 0);
  EXPECT_EQ(run.events, 0);
  EXPECT_EQ(run.drops, 0);
  EXPECT_LT(run.excess, 0.1);  // c_w of a carton left at rest is 1: the excess is its resting jitter
}

TEST_F(Stack, PullingTheBottomOutDropsTheTwoAbove) {
  // With the bottom carton gone the two above lose their support and fall its height, 0.30 m,
  // far past the 5 cm that counts as falling.
  FixedOrder bottom_up({0, 1, 2});
  const Execution run = execute(scene, truth, *world, bottom_up, settings);
  ASSERT_FALSE(run.steps.empty());
  const ExecutedStep& first = run.steps.front();
  EXPECT_EQ(first.removed, 0) << first.attempts.front().message;
  const auto fell = [&](int o) { return std::count(first.fell.begin(), first.fell.end(), o) == 1; };
  const auto lost = [&](int o) { return std::count(first.dropped.begin(), first.dropped.end(), o) == 1; };
  EXPECT_TRUE(fell(1) || lost(1));
  EXPECT_TRUE(fell(2) || lost(2));
  EXPECT_GE(first.events, 2);
  EXPECT_GT(first.excess, 1.0);  // two cartons swept through a fall of their own height
}

TEST_F(Stack, NoisyRunsRepeatForTheirSeed) {
  settings.perception_noise = {0.003, 0.0175};
  settings.seed = 5;
  FixedOrder a({2, 1, 0}), b({2, 1, 0});
  const Execution one = execute(scene, truth, *world, a, settings);
  const Execution two = execute(scene, truth, *world, b, settings);
  ASSERT_EQ(one.steps.size(), two.steps.size());
  EXPECT_EQ(one.excess, two.excess);  // to the bit
  EXPECT_EQ(a.decisions, 2);          // a new perception and decision every step but the last, which has no choice
}

TEST_F(Stack, OpenLoopDecidesOnce) {
  settings.replan = false;
  settings.perception_noise = {0.003, 0.0175};
  FixedOrder top_down({2, 1, 0});
  const Execution run = execute(scene, truth, *world, top_down, settings);
  EXPECT_TRUE(run.emptied);
  EXPECT_EQ(top_down.decisions, 1);
}

TEST_F(Stack, GreedyFindsTheTopDownOrderItself) {
  ThreadPoolDispatcher dispatcher(*world, 2);
  PlannerSettings planner;
  planner.engine = EngineKind::mujoco;
  const auto greedy = make_policy(PolicyKind::greedy, {&scene, &dispatcher, planner, 0, true});
  const Execution run = execute(scene, truth, *world, *greedy, settings);
  ASSERT_TRUE(run.emptied);
  EXPECT_EQ(run.steps[0].removed, 2);  // the only removal that drops nothing
  EXPECT_EQ(run.events, 0);
}

}  // namespace
}  // namespace sda
