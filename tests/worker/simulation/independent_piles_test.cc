// Tests worker/simulation/independent_piles.h and coordinator/search/pile_merge.h on real
// Simbody: which objects form piles, a plan made pile by pile against the whole scene's, and a
// disturbance that travels from one pile to another breaking the certificate.
#include "worker/simulation/independent_piles.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/search/pile_merge.h"
#include "coordinator/search/planner.h"
#include "tests/doubles/settles_as_given.h"
#include "tests/worker/simulation/locality_scenes.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {
namespace {

// Two stacks of two cartons 1 m apart and, at the back of the left one, a third carton touching it.
const std::string kTwoPiles = R"(name: two-piles
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
workspace: {min: [-0.3, -1.2, -0.02], max: [0.9, 1.2, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: a_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.4, -0.5, 0.15]}}
  - {name: a_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.4, -0.5, 0.45]}}
  - {name: b_bottom, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0.5, 0.15]}}
  - {name: b_top, box: {size: [0.4, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0.5, 0.45]}}
  - {name: a_back, box: {size: [0.2, 0.3, 0.3]}, mass: 2, pose: {xyz: [0.705, -0.5, 0.15]}}
)";

std::vector<std::string> names(const Scene& scene, const std::vector<int>& objects) {
  std::vector<std::string> out;
  for (int i : objects) out.push_back(scene.objects[i].name);
  return out;
}

TEST(IndependentPiles, ObjectsThatCanReachEachOtherShareAPile) {
  // The left stack and the carton behind it touch (their boxes are within the 2 cm margin) and
  // the gripper reaches a_back only through the stack; the right stack is 0.7 m away.
  const Scene scene = scene_text(kTwoPiles);
  const auto piles = independent_piles(scene, perceived_configuration(scene), SimulationSettings{}, 0.02);
  ASSERT_EQ(piles.size(), 2u);
  EXPECT_EQ(names(scene, piles[0]), (std::vector<std::string>{"a_bottom", "a_top", "a_back"}));
  EXPECT_EQ(names(scene, piles[1]), (std::vector<std::string>{"b_bottom", "b_top"}));
}

TEST(IndependentPiles, PlanningPileByPileGivesTheWholeScenesPlan) {
  // Whole scene against piles planned apart and merged (pile_merge.h): the same best cost, up to
  // the micrometre jitter of the resting pile in the whole scene, the same order within each
  // pile, and the merge rule's join: the first pile's last object costs c_w = 1.
  const Scene scene = scene_text(kTwoPiles);
  const SimbodySimulator simulator(scene);
  const Configuration root = simulator.settle(perceived_configuration(scene)).child;
  PlannerSettings settings;
  ThreadPoolDispatcher whole_dispatcher(simulator, 2);
  const Plan whole = Planner(scene, whole_dispatcher, settings).plan(root);
  ASSERT_FALSE(whole.ranked.empty());

  const auto piles = independent_piles(scene, root, simulator.settings(), 0.02);
  ASSERT_EQ(piles.size(), 2u);
  std::vector<Plan> plans;
  std::vector<Configuration> roots;
  for (std::size_t g = 0; g < piles.size(); ++g) {
    const PileSimulator pile(scene, simulator, restricted(root, piles[1 - g]));
    ThreadPoolDispatcher dispatcher(pile, 2);
    roots.push_back(restricted(root, piles[g]));
    plans.push_back(Planner(scene, dispatcher, settings).plan(roots.back()));
    EXPECT_TRUE(pile.independent()) << pile.breach();
  }
  const Plan merged_plan = merge_pile_plans(plans, roots, settings.cost, settings.top_k);
  ASSERT_FALSE(merged_plan.ranked.empty());
  EXPECT_EQ(merged_plan.status, PlanStatus::optimal);
  EXPECT_NEAR(merged_plan.ranked[0].cost, whole.ranked[0].cost, 1e-3);
  EXPECT_NEAR(merged_plan.ranked[0].cost, plans[0].ranked[0].cost + plans[1].ranked[0].cost + 1, 1e-12);
  for (const auto& pile : piles) {
    auto within_pile = [&](const std::vector<int>& order) {
      std::vector<int> out;
      for (int i : order)
        if (std::count(pile.begin(), pile.end(), i)) out.push_back(i);
      return out;
    };
    EXPECT_EQ(names(scene, within_pile(merged_plan.ranked[0].order)), names(scene, within_pile(whole.ranked[0].order)));
  }
  const auto joins = std::count_if(merged_plan.ranked[0].steps.begin(), merged_plan.ranked[0].steps.end(),
                                   [](const PlanStep& s) { return s.last_of_pile; });
  EXPECT_EQ(joins, 1);
  EXPECT_LT(merged_plan.statistics.simulations_run, whole.statistics.simulations_run);
  EXPECT_EQ(merged_plan.statistics.nodes_accounted(), merged_plan.statistics.full_tree);
}

TEST(IndependentPiles, ADisturbanceThatTravelsToAnotherPileBreaksTheCertificate) {
  // The scene of Locality.ADisturbanceThatTravelsWidensTheSet: the cube, 14 cm beside the box,
  // is reached by no influence set, and is its own pile. Pulling the box out lets the panel fall
  // flat onto it: the box's removal must be caught reaching the cube.
  const Scene scene = panel_falls_onto_a_cube(-0.34);

  const SimbodySimulator simulator(scene);
  const Configuration root = simulator.settle(perceived_configuration(scene)).child;
  const auto piles = independent_piles(scene, root, simulator.settings(), 0.02);
  ASSERT_EQ(piles.size(), 2u);
  EXPECT_EQ(names(scene, piles[1]), std::vector<std::string>{"cube"});
  const PileSimulator pile(scene, simulator, restricted(root, piles[1]));
  Job job;
  job.configuration = restricted(root, piles[0]);
  job.active = scene.object_index("box");
  pile.simulate(job);
  EXPECT_FALSE(pile.independent());
  EXPECT_NE(pile.breach().find("moved 'panel' within reach of 'cube'"), std::string::npos) << pile.breach();
}

// A test double, not physics: every removal makes the panel fall out of the workspace, as a
// step with finite drops may (Job::drops), leaving it at `left_at`.
class PanelFallsOut final : public SettlesAsGiven {
 public:
  PanelFallsOut(const Scene& scene, Eigen::Vector3d left_at) : panel_(scene.object_index("panel")), left_at_(left_at) {}
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    o.child = without(o.child, panel_);
    o.dropped.push_back({panel_, 0.3, 1.5, {left_at_, Eigen::Quaterniond::Identity()}});
    return o;
  }

 private:
  int panel_;
  Eigen::Vector3d left_at_;
};

TEST(IndependentPiles, AnObjectThatFallsOutPastAnotherPileBreaksTheCertificate) {
  // The panel (y 0.10-0.25 as it leans) leaves the workspace past x = -0.6 at y 0.33, the cube's
  // (y 0.28-0.38, x 0.05-0.15): on its way it crossed the cube's place.
  const Scene scene = panel_dragged_past_a_cube(0.33);
  const PanelFallsOut falls(scene, {-0.61, 0.33, 0.25});
  const Configuration root = perceived_configuration(scene);
  const int cube = scene.object_index("cube");
  const PileSimulator pile(scene, falls, restricted(root, {cube}));
  Job job;
  job.configuration = restricted(root, {scene.object_index("box"), scene.object_index("panel")});
  job.active = scene.object_index("box");
  EXPECT_TRUE(pile.independent());
  pile.simulate(job);
  EXPECT_FALSE(pile.independent());
  EXPECT_NE(pile.breach().find("removing 'box' made 'panel' fall out of the workspace within reach of 'cube'"),
            std::string::npos)
      << pile.breach();
}

TEST(IndependentPiles, AnObjectThatFallsOutAwayFromTheOtherPilesKeepsTheCertificate) {
  // The same fall, out of the workspace at y = -0.2, away from the cube: from its start (y up to
  // 0.25) to there the panel stays 3 cm from the cube (y from 0.28), beyond the 2 cm margin.
  const Scene scene = panel_dragged_past_a_cube(0.33);
  const PanelFallsOut falls(scene, {-0.61, -0.2, 0.25});
  const Configuration root = perceived_configuration(scene);
  const PileSimulator pile(scene, falls, restricted(root, {scene.object_index("cube")}));
  Job job;
  job.configuration = restricted(root, {scene.object_index("box"), scene.object_index("panel")});
  job.active = scene.object_index("box");
  pile.simulate(job);
  EXPECT_TRUE(pile.independent()) << pile.breach();
}

}  // namespace
}  // namespace sda
