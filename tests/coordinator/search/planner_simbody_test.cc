// Tests coordinator/search/planner.h with the real Simbody simulator: the three-carton stack, and
// the plan for 1 and 2 simulators on the paper's scene 1.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/search/planner.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {
namespace {

TEST(PlannerWithSimbody, ThreeStackedCartonsComeOffTopFirst) {
  // Pulling a carton with others on it drops them or carries them out of the workspace
  // (tests/worker): every order but top → middle → bottom has an infinite-cost step, and that
  // one disturbs nothing (c_w ≈ 1 per step).
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  const SimbodySimulator simulator(scene);
  const Outcome settled = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok);
  for (SearchMode mode : {SearchMode::paper, SearchMode::best}) {
    ThreadPoolDispatcher dispatcher(simulator, 2);
    PlannerSettings settings;
    settings.mode = mode;
    const Plan plan = Planner(scene, dispatcher, settings).plan(settled.child);
    ASSERT_FALSE(plan.ranked.empty()) << to_string(mode);
    const std::vector<int> expected{scene.object_index("top"), scene.object_index("middle"),
                                    scene.object_index("bottom")};
    EXPECT_EQ(plan.ranked[0].order, expected) << to_string(mode);
    // Lifting the top carton off, then the middle one, leaves the rest where it settled: only
    // settling creep (< 0.4 mm, docs/simulation.md) moves them, so c_w stays within 0.2 % of 1
    // (measured 1.0002 and 1.0004). 1 mm of shift on a 0.3 m carton would already read ≈ 1.003.
    ASSERT_EQ(plan.ranked[0].steps.size(), 3u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(plan.ranked[0].steps[i].cost, 1.0);
      EXPECT_LT(plan.ranked[0].steps[i].cost, 1.002) << "step " << i;
    }
    EXPECT_EQ(plan.statistics.nodes_accounted(), plan.statistics.full_tree);
  }
}

Plan plan_scene1(const Scene& scene, const SimbodySimulator& simulator, const Configuration& root, int threads,
                 bool use_cache) {
  ThreadPoolDispatcher dispatcher(simulator, threads);
  PlannerSettings settings;
  settings.use_cache = use_cache;
  return Planner(scene, dispatcher, settings).plan(root);
}

TEST(PlannerWithSimbody, ThePlanIsTheSameForOneAndTwoSimulators) {
  // On real physics, reuse is not exact: a configuration reached by another order is only
  // similar, so an outcome stored from one branch answers another. The search consumes outcomes
  // in its own order and stores only what it consumed, so the plan, the costs to the bit and
  // the node counts must not depend on which simulator finished first. Scene 1 reuses outcomes.
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/logistics/scene1.yaml");
  const SimbodySimulator simulator(scene);
  const Outcome settled = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok);
  for (bool use_cache : {true, false}) {
    const Plan one = plan_scene1(scene, simulator, settled.child, 1, use_cache);
    const Plan two = plan_scene1(scene, simulator, settled.child, 2, use_cache);
    SCOPED_TRACE(use_cache ? "cache on" : "cache off");
    if (use_cache) {
      EXPECT_GT(one.statistics.known_subtree, 0);  // the cache was used
    }
    ASSERT_EQ(one.ranked.size(), two.ranked.size());
    for (std::size_t r = 0; r < one.ranked.size(); ++r) {
      EXPECT_EQ(one.ranked[r].order, two.ranked[r].order);
      EXPECT_EQ(one.ranked[r].cost, two.ranked[r].cost);  // bit for bit
    }
    EXPECT_EQ(one.statistics.simulated, two.statistics.simulated);
    EXPECT_EQ(one.statistics.known_subtree, two.statistics.known_subtree);
    EXPECT_EQ(one.statistics.bound, two.statistics.bound);
    EXPECT_EQ(one.statistics.out_of_workspace, two.statistics.out_of_workspace);
  }
}

}  // namespace
}  // namespace sda
