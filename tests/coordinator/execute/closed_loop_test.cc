// Closed-loop execution in a real MuJoCo world: the three-carton stack of scenes/examples.
#include "coordinator/execute/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/scene/scene_loader.h"
#include "common/search/job.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/report/execution_report.h"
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
  // `kind` run closed-loop, simulating on the world's engine with two threads.
  Execution run_simulating(PolicyKind kind) {
    ThreadPoolDispatcher dispatcher(*world, 2);
    PlannerSettings planner;
    planner.engine = EngineKind::mujoco;
    const auto policy = make_policy(kind, {&scene, &dispatcher, planner, 0, true});
    return execute(scene, truth, *world, *policy, settings);
  }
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
  // c_w of a carton left at rest is 1, and nothing here should move: the physics tests hold such
  // a step under 1.002, so two simulated steps leave an excess under 0.004 (measured 0.0000).
  EXPECT_LT(run.excess, 2 * 0.002);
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

TEST_F(Stack, APerceptionThatCannotRestIsDrawnAgainThenTheStepIsDecidedOnTheTruthAndSaysSo) {
  FixedOrder top_down({2, 1, 0});
  // Half a millimetre and a tenth of a degree: the stack rests as perceived, first time.
  settings.perception_noise = {0.0005, 0.00175};
  const Execution calm = execute(scene, truth, *world, top_down, settings);
  ASSERT_EQ(calm.steps.size(), 3u);
  for (const ExecutedStep& s : calm.steps) {
    EXPECT_FALSE(s.perceived_truth);
    EXPECT_EQ(s.perception_redraws, 0);
  }
  // 20 cm per axis on 30 cm cartons: each one is left in the air or driven into another, and
  // falls or is pushed out by more than the 5 cm a settling may move it. Every draw fails, and
  // the robot decides on the true poses.
  settings.perception_noise = {0.2, 0};
  settings.perception_draws = 3;
  const Execution wild = execute(scene, truth, *world, top_down, settings);
  ASSERT_TRUE(wild.emptied) << wild.message;
  for (std::size_t i = 0; i + 1 < wild.steps.size(); ++i) {  // the last step has one object and nothing to perceive
    EXPECT_TRUE(wild.steps[i].perceived_truth) << "step " << i + 1;
    EXPECT_EQ(wild.steps[i].perception_redraws, 3) << "step " << i + 1;
  }
  EXPECT_EQ(calm.perceived_truth, 0);
  EXPECT_EQ(wild.perceived_truth, static_cast<int>(wild.steps.size()) - 1);
  EXPECT_EQ(wild.excess, calm.excess);  // the same world and the same order: the same damage, to the bit
  std::ostringstream printed;
  print_execution(scene, wild, printed);
  EXPECT_NE(printed.str().find(std::to_string(wild.steps.size() - 1) + " of 3 steps decided on the true poses"),
            std::string::npos)
      << printed.str();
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
  const Execution run = run_simulating(PolicyKind::greedy);
  ASSERT_TRUE(run.emptied);
  EXPECT_EQ(run.steps[0].removed, 2);  // the only removal that drops nothing
  EXPECT_EQ(run.events, 0);
}

// With no perception noise the robot perceives the world's own state, and MuJoCo is
// deterministic: greedy's prediction of each removal it carries out is the world's removal, to
// the bit. Every step but the last (taken with nothing left to simulate) has one.
TEST_F(Stack, WithoutNoiseGreedyPredictsWhatTheWorldDoesExactly) {
  const Execution run = run_simulating(PolicyKind::greedy);
  ASSERT_TRUE(run.emptied);
  EXPECT_EQ(run.predicted_attempts, 2);
  EXPECT_EQ(run.prediction_error, 0.0);
  for (std::size_t s = 0; s + 1 < run.steps.size(); ++s)
    EXPECT_EQ(run.steps[s].attempts.back().predicted, run.steps[s].attempts.back().cost) << "step " << s;
  EXPECT_TRUE(std::isnan(run.steps.back().attempts.back().predicted));  // the last object: nothing predicted
}

// Open-loop, the search's plan says what each of its steps costs; with no noise the world
// carries out exactly the configurations it planned on, so each step costs what the plan said.
// A rule of thumb simulates nothing and predicts nothing.
TEST_F(Stack, OpenLoopThePlansStepsAreWhatTheWorldDoesAndARuleOfThumbPredictsNothing) {
  settings.replan = false;
  const Execution run = run_simulating(PolicyKind::sda);
  ASSERT_TRUE(run.emptied);
  EXPECT_EQ(run.predicted_attempts, 2);
  EXPECT_EQ(run.prediction_error, 0.0);
  FixedOrder top_down({2, 1, 0});
  EXPECT_EQ(execute(scene, truth, *world, top_down, settings).predicted_attempts, 0);
}

// A pillar (0.08 × 0.08 × 0.5 m) stands behind a 0.3 m carton, its foot on the floor and its
// face on the carton's top back edge, leaning 15° towards the opening. Worked out for the
// pose: tilted by −15° about y, its lowest corner is 0.2518 m below its centre and its front
// face meets the edge (0.55, 0.3) 0.3106 m up from that corner, so the centre sits at
// (0.6043, 0.2518). Leaning on the edge it needs floor friction of only 0.08 (the edge bears
// 0.084 of its weight: gravity's arm 0.026 m over the face's 0.3106 m). With the carton gone
// it pivots on its foot and lies down on the floor inside the container: its centre falls from
// 0.25 m to 0.04 m (past the 5 cm of a fall), and it turns through about 75° (past the 30° of
// a tip), and it stays in the workspace (it reaches x ≈ 0.13, the workspace starts at −0.5).
constexpr const char* kLeaningPillar = R"(name: leaning-pillar
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.9}}
workspace: {min: [-0.5, -0.8, -0.02], max: [0.95, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
gripper: {box: {size: [0.04, 0.16, 0.10]}, speed: 0.25}
objects:
  - {name: carton, box: {size: [0.30, 0.30, 0.30]}, mass: 4.0, pose: {xyz: [0.40, 0, 0.15]}}
  - {name: pillar, box: {size: [0.08, 0.08, 0.50]}, mass: 1.0, pose: {xyz: [0.6043, 0, 0.2518], rpy_deg: [0, -15, 0]}}
)";

TEST(LeaningPillar, TakingTheCartonItLeansOnTopplesItInsideTheContainerAndItCountsAsTippedAndFallen) {
  const Scene scene = parse_scene(kLeaningPillar, "leaning_pillar.yaml", SDA_TEST_DATA_DIR);
  const std::unique_ptr<EngineSimulator> world = make_simulator(EngineKind::mujoco, scene);
  const Outcome settled = world->settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  ExecutionSettings settings;
  settings.planner.engine = EngineKind::mujoco;
  FixedOrder carton_first({0, 1});
  const Execution run = execute(scene, settled.child, *world, carton_first, settings);
  ASSERT_FALSE(run.steps.empty());
  const ExecutedStep& first = run.steps.front();
  ASSERT_EQ(first.removed, 0) << (first.attempts.empty() ? "" : first.attempts.front().message);
  EXPECT_TRUE(first.dropped.empty()) << "the pillar must stay in the workspace for this test";
  EXPECT_EQ(first.tipped, std::vector<int>{1});
  EXPECT_EQ(first.fell, std::vector<int>{1});
  EXPECT_EQ(first.events, 1);  // one object, fallen and tipped, is one event
}

}  // namespace
}  // namespace sda
