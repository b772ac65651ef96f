// The harder scenes of scenes/, planned in MuJoCo: where every order disturbs something, the plan
// says so, and the plan's first removal is the one a person would make.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/search/planner.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

Plan plan_scene(const std::string& file, const Scene& scene) {
  const auto simulator = make_simulator(EngineKind::mujoco, scene);
  const Outcome settled = simulator->settle(perceived_configuration(scene));
  EXPECT_EQ(settled.status, OutcomeStatus::ok) << file << ": " << settled.message;
  ThreadPoolDispatcher dispatcher(*simulator, 2);
  PlannerSettings settings;
  settings.engine = EngineKind::mujoco;
  return Planner(scene, dispatcher, settings).plan(settled.child);
}

std::string first_removal(const Scene& scene, const Plan& plan) {
  return plan.ranked.empty() ? "" : scene.objects[plan.ranked[0].order[0]].name;
}

TEST(HarderScenes, InTheLeaningStackEveryOrderLetsCartonsFall) {
  // Only front is reachable; without it middle and back lean on nothing and fall forward,
  // each sweeping through much of its own volume: a step cost past the paper's 2.0 threshold.
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/logistics/leaning_stack.yaml");
  const Plan plan = plan_scene("leaning_stack", scene);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(first_removal(scene, plan), "front");
  EXPECT_GT(plan.ranked[0].steps[0].cost, 2.0);
}

TEST(HarderScenes, InTheInterlockedContainerTheTallCartonsCannotBothStay) {
  // Whichever leaning carton goes first, the other one falls: the best order still has one
  // step past 2.0, and it takes the flat carton at the front first, as a person would.
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/logistics/interlocked.yaml");
  const Plan plan = plan_scene("interlocked", scene);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(first_removal(scene, plan), "flat");
  double worst = 0;
  for (const auto& step : plan.ranked[0].steps) worst = std::max(worst, step.cost);
  EXPECT_GT(worst, 2.0);
}

TEST(HarderScenes, OnTheShelfTheCanBeforeTheRampGoesFirst) {
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/supermarket/tipped_products.yaml");
  const Plan plan = plan_scene("tipped_products", scene);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(first_removal(scene, plan), "front_can");
}

}  // namespace
}  // namespace sda
