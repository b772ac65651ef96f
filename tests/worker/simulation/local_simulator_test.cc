// Tests worker/simulation/local_simulator.h on real Simbody: the influence set, certified local
// removals against the whole configuration, and a disturbance that travels widening the set.
#include "worker/simulation/local_simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/search/planner.h"
#include "tests/worker/simulation/locality_scenes.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {
namespace {

Job removal(const Configuration& c, int active) {
  Job job;
  job.configuration = c;
  job.active = active;
  return job;
}

TEST(Locality, TheInfluenceSetIsThePileTheRemovalReaches) {
  // Taking a pile's top carton touches the carton under it (which holds it up) and nothing of
  // the other pile, 1 m away; taking a bottom carton reaches the one on it.
  const Scene scene = two_stacks();
  const Configuration c = perceived_configuration(scene);
  const SimulationSettings settings;
  EXPECT_EQ(influence_set(scene, c, scene.object_index("a_top"), settings, 0.02),
            std::vector<int>{scene.object_index("a_bottom")});
  EXPECT_EQ(influence_set(scene, c, scene.object_index("b_bottom"), settings, 0.02),
            std::vector<int>{scene.object_index("b_top")});
}

TEST(Locality, LocalRemovalsCostWhatTheWholeSceneCosts) {
  // Every first removal, certified locally, against the same removal in the whole scene. The
  // other pile rests in the whole scene, moving micrometres (docs/simulation.md): the costs
  // agree to 1e-4, and the statuses exactly.
  const Scene scene = two_stacks();
  const SimbodySimulator whole(scene);
  const LocalSimulator local(scene, whole, whole.settings());
  const Configuration root = whole.settle(perceived_configuration(scene)).child;
  for (int active : root.objects) {
    const Outcome a = whole.simulate(removal(root, active));
    const Outcome b = local.simulate(removal(root, active));
    SCOPED_TRACE(scene.objects[active].name);
    EXPECT_EQ(b.status, a.status) << b.message << " / " << a.message;
    EXPECT_LT(b.stats.objects_simulated, 4);  // the other pile was left out
    if (a.status == OutcomeStatus::ok) {
      EXPECT_NEAR(b.costs.weighted_swept_volume, a.costs.weighted_swept_volume, 1e-4);
      EXPECT_NEAR(b.costs.swept_volume, a.costs.swept_volume, 1e-4);
      EXPECT_NEAR(b.costs.pose_shift, a.costs.pose_shift, 1e-4);
    }
    ASSERT_EQ(b.child.objects, a.child.objects);
    for (std::size_t i = 0; i < a.child.poses.size(); ++i)
      EXPECT_LT((b.child.poses[i].position - a.child.poses[i].position).norm(), 1e-3) << "object " << i;
  }
  EXPECT_EQ(local.counters().local, 4);
}

TEST(Locality, TheSameNeighbourhoodInAnotherBranchIsReusedToTheBit) {
  // Taking a_top with the other pile whole, then with b_top gone: a_top's influence set (a_bottom)
  // and the gripper's path are the same, so the second removal comes from the local cache. It
  // must equal, to the bit, what simulating it afresh gives (a simulator without a cache).
  const Scene scene = two_stacks();
  const SimbodySimulator whole(scene);
  const LocalSimulator cached(scene, whole, whole.settings());
  LocalitySettings no_cache;
  no_cache.cache_entries = 0;
  const LocalSimulator fresh(scene, whole, whole.settings(), no_cache);
  const Configuration root = whole.settle(perceived_configuration(scene)).child;
  const int a_top = scene.object_index("a_top");
  cached.simulate(removal(root, a_top));
  const Configuration later = without(root, scene.object_index("b_top"));
  const Outcome reused = cached.simulate(removal(later, a_top));
  EXPECT_EQ(cached.counters().reused, 1);
  const Outcome simulated = fresh.simulate(removal(later, a_top));
  EXPECT_EQ(fresh.counters().reused, 0);
  EXPECT_EQ(reused.status, simulated.status);
  EXPECT_EQ(reused.costs.weighted_swept_volume, simulated.costs.weighted_swept_volume);
  EXPECT_EQ(reused.costs.pose_shift, simulated.costs.pose_shift);
  ASSERT_EQ(reused.child.objects, simulated.child.objects);
  for (std::size_t i = 0; i < simulated.child.poses.size(); ++i)
    EXPECT_EQ(reused.child.poses[i].position, simulated.child.poses[i].position) << "object " << i;
  // With a_bottom 0.1 mm away from where it was, the neighbourhood differs: no reuse.
  Configuration moved = root;
  moved.poses[static_cast<std::size_t>(scene.object_index("a_bottom"))].position.y() += 1e-4;
  cached.simulate(removal(moved, a_top));
  EXPECT_EQ(cached.counters().reused, 1) << "a different neighbourhood was taken from the cache";
}

// A random row of cartons on the floor against the back wall: each slot 0.4 m wide holds a
// carton of random size, and on it, half the time, a smaller one. Seeded: the same every run.
std::string random_row(unsigned seed, int slots) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> depth(0.2, 0.4), width(0.15, 0.3), height(0.15, 0.3), unit(0, 1);
  std::string yaml = R"(name: random-row
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -0.85}}
workspace: {min: [-0.3, -1.5, -0.02], max: [0.9, 1.5, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
)";
  int n = 0;
  for (int slot = 0; slot < slots; ++slot) {
    const double y = -0.6 + 0.4 * slot + (unit(random) - 0.5) * 0.05;
    const double d = depth(random), w = width(random), h = height(random);
    auto carton = [&](double dd, double ww, double hh, double z) {
      yaml += "  - {name: c" + std::to_string(n++) + ", box: {size: [" + std::to_string(dd) + ", " +
              std::to_string(ww) + ", " + std::to_string(hh) + "]}, mass: 2, pose: {xyz: [" +
              std::to_string(0.845 - dd / 2) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]}}\n";
    };
    carton(d, w, h, h / 2);
    if (unit(random) < 0.5) {
      const double h2 = height(random) * 0.8;
      carton(d * 0.8, w * 0.8, h2, h + h2 / 2);
    }
  }
  return yaml;
}

TEST(Locality, OnRandomRowsLocalAndWholeSceneRemovalsAgree) {
  // Every first removal of two random rows, local against whole scene. What locality leaves
  // out is objects far from the removal, and in a whole-scene run those may go on creeping
  // (regularised friction: "at rest" after settling allows up to 5 mm/s). Measured on these rows:
  // c_w up to 0.9 % higher whole than local. So: statuses equal; the local cost never above the
  // whole scene's (it only drops far motion), and at most 1.5 % below.
  for (unsigned seed : {11u, 12u}) {
    const Scene scene = scene_text(random_row(seed, 3));
    const SimbodySimulator whole(scene);
    const LocalSimulator local(scene, whole, whole.settings());
    const Configuration root = whole.settle(perceived_configuration(scene)).child;
    for (int active : root.objects) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + scene.objects[active].name);
      const Outcome a = whole.simulate(removal(root, active));
      const Outcome b = local.simulate(removal(root, active));
      EXPECT_EQ(b.status, a.status) << b.message << " / " << a.message;
      if (a.status != OutcomeStatus::ok || b.status != OutcomeStatus::ok) continue;
      EXPECT_LE(b.costs.weighted_swept_volume, a.costs.weighted_swept_volume + 1e-4);
      EXPECT_GE(b.costs.weighted_swept_volume, a.costs.weighted_swept_volume - 1.5e-2);
      EXPECT_LE(b.costs.swept_volume, a.costs.swept_volume + 1e-4);
      EXPECT_GE(b.costs.swept_volume, a.costs.swept_volume - 1.5e-2);
    }
    EXPECT_GT(local.counters().local, 0) << "no removal was simulated with fewer objects";
  }
}

TEST(Locality, TwoSeparatedPilesGetThePlanOfTheWholeScene) {
  // Tops before bottoms in each pile; the local plan costs what the whole scene's does (to the
  // resting jitter of the pile left out), and respects the same order within each pile.
  const Scene scene = two_stacks();
  const SimbodySimulator whole(scene);
  const LocalSimulator local(scene, whole, whole.settings());
  const Configuration root = whole.settle(perceived_configuration(scene)).child;
  auto plan = [&](const Simulator& sim) {
    ThreadPoolDispatcher dispatcher(sim, 2);
    return Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  };
  const Plan a = plan(whole), b = plan(local);
  ASSERT_FALSE(a.ranked.empty());
  ASSERT_FALSE(b.ranked.empty());
  EXPECT_NEAR(b.ranked[0].cost, a.ranked[0].cost, 1e-3);
  const auto& order = b.ranked[0].order;
  const auto at = [&](const char* name) {
    return std::find(order.begin(), order.end(), scene.object_index(name)) - order.begin();
  };
  EXPECT_LT(at("a_top"), at("a_bottom"));
  EXPECT_LT(at("b_top"), at("b_bottom"));
}

TEST(Locality, ADisturbanceThatTravelsWidensTheSet) {
  // A 0.5 m panel leans on the box's top edge; a cube stands beside the box on its far side,
  // 14 cm from it. Pulled out, the box leaves the panel to fall flat across its place, onto the
  // cube: the certificate must see the panel travel there and widen the set to the cube, and
  // the outcome must then be the whole scene's.
  const Scene scene = panel_falls_onto_a_cube(-0.34);

  const SimbodySimulator whole(scene);
  const LocalSimulator local(scene, whole, whole.settings());
  const Configuration root = whole.settle(perceived_configuration(scene)).child;
  const int box = scene.object_index("box");
  EXPECT_EQ(influence_set(scene, root, box, whole.settings(), 0.02), std::vector<int>{scene.object_index("panel")});
  const Outcome a = whole.simulate(removal(root, box));
  const Outcome b = local.simulate(removal(root, box));
  EXPECT_EQ(b.stats.local_runs, 2) << "the panel's travel was not noticed";
  EXPECT_EQ(b.stats.objects_simulated, 3);
  EXPECT_EQ(local.counters().widenings, 1);
  EXPECT_EQ(b.status, a.status) << b.message << " / " << a.message;
  // Once widened it is the whole scene: the same simulation, to the bit.
  ASSERT_EQ(b.child.objects, a.child.objects);
  for (std::size_t i = 0; i < a.child.poses.size(); ++i)
    EXPECT_EQ(b.child.poses[i].position, a.child.poses[i].position);
}

}  // namespace
}  // namespace sda
