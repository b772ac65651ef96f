// Tests coordinator/search/planner.h with the real Simbody simulator on the three-carton stack.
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
    EXPECT_LT(plan.ranked[0].cost, 2.2);  // two steps of c_w < 1.1
    EXPECT_EQ(plan.statistics.nodes_accounted(), plan.statistics.full_tree);
  }
}

}  // namespace
}  // namespace sda
