// Tests worker/simulation/grasp_planner.h (the candidates) and the simulator's fallback when an
// approach is blocked, with real Simbody, on shelves where the access centre does not work.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/worker/engines/settle_and_remove.h"
#include "worker/simulation/grasp_planner.h"

namespace sda {
namespace {

Removed remove(const Scene& scene, const std::string& name, const SimulationSettings& settings = {}) {
  return settle_and_remove(scene, name, settings);
}

// How far `object` moved between `before` and `after` (a passive object of the removal).
double moved(const Configuration& before, const Configuration& after, int object) {
  const auto at = [&](const Configuration& c) {
    return c.poses[std::find(c.objects.begin(), c.objects.end(), object) - c.objects.begin()].position;
  };
  return (at(after) - at(before)).norm();
}

TEST(GraspCandidates, ALyingCanInFrontOfABoxIsRemovedWithoutDroppingAnything) {
  // The can (r 3.3 cm) lies in front of the cereal box. The paddle is 10 cm tall: centred on the
  // can's axis its lower edge would be 1.7 cm into the board, and from above its 16 cm reach
  // covers the box's front. Shifted up until its lower edge is shift_clearance (1 cm) above the
  // can's lowest point, it touches nothing but the can.
  const Scene scene = scene_file("scenes/supermarket/lying_can.yaml");
  const Removed r = remove(scene, "lying_can");
  ASSERT_EQ(r.outcome.status, OutcomeStatus::ok) << r.outcome.message;
  EXPECT_NE(r.outcome.grasp.find("shifted up 2.7 cm"), std::string::npos) << r.outcome.grasp;
  // Nothing drops: the cereal box, touched by nobody, keeps its place to settling creep.
  EXPECT_LT(moved(r.settled, r.outcome.child, scene.object_index("cereal")), 0.005);
  EXPECT_LT(r.outcome.costs.weighted_swept_volume, 1.1);
}

TEST(GraspCandidates, ACandidateWhosePaddleWouldEnterTheSupportIsNeverSimulated) {
  // Geometry: every feasible candidate keeps the whole paddle above the board's top (z 1.00)
  // all along its path, to the path clearance; the access centre is not among them.
  const Scene scene = scene_file("scenes/supermarket/lying_can.yaml");
  const SimulationSettings settings;
  const auto grasps = plan_grasps(scene, perceived_configuration(scene), scene.object_index("lying_can"), settings);
  int feasible = 0;
  for (const GraspPlan& g : grasps) {
    if (!g.feasible) continue;
    ++feasible;
    EXPECT_NE(g.name, "access");
    for (int i = 0; i <= 100; ++i) {
      Pose paddle;
      paddle.position = g.path.position(g.release_time * i / 100);
      paddle.orientation = g.paddle_orientation;
      double lowest = INFINITY;
      for (const auto& p : transformed(hull_points(scene.gripper.box), paddle)) lowest = std::min(lowest, p.z());
      EXPECT_GE(lowest, 1.00 - settings.path_clearance) << g.name << " at " << i << "%";
    }
  }
  EXPECT_GE(feasible, 1);
  EXPECT_LE(feasible, settings.max_grasp_attempts);
}

// A floor and a back wall (front face at x 0.70), open to -x; the objects follow.
const std::string kWall = R"(name: wall
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: wall, box: {size: [0.04, 1.0, 0.6]}, pose: {xyz: [0.72, 0, 0.3]}}
workspace: {min: [-0.5, -0.6, -0.02], max: [1.0, 0.6, 1.0]}
access: {direction: [-1, 0, 0]}
objects:
)";

// A thin, tall box between two lower ones, all against the wall, 5 mm apart.
const std::string kThinBox = kWall + R"(
  - {name: thin, box: {size: [0.2, 0.03, 0.30]}, mass: 0.4, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: left, box: {size: [0.2, 0.15, 0.15]}, mass: 1.0, pose: {xyz: [0.6, -0.095, 0.075]}}
  - {name: right, box: {size: [0.2, 0.15, 0.15]}, mass: 1.0, pose: {xyz: [0.6, 0.095, 0.075]}}
)";

TEST(GraspCandidates, AThinBoxBetweenTwoOthersIsGraspedFromACandidateThatFits) {
  // The paddle (16 cm wide) is wider than the thin box's 3 cm face whichever way it is rolled, so
  // at the face's centre it would press on both neighbours' fronts. Shifted up until flush with
  // the top (the paddle's 10 cm height within the face's 30 cm) it is 5 cm above their tops
  // (15 cm) and touches nothing else: the neighbours stay put.
  const Scene scene = scene_text(kThinBox);
  const Removed r = remove(scene, "thin");
  ASSERT_EQ(r.outcome.status, OutcomeStatus::ok) << r.outcome.message;
  EXPECT_NE(r.outcome.grasp.find("shifted up 10.0 cm"), std::string::npos) << r.outcome.grasp;
  for (const char* neighbour : {"left", "right"})
    EXPECT_LT(moved(r.settled, r.outcome.child, scene.object_index(neighbour)), 0.005) << neighbour;
}

TEST(GraspCandidates, TheJuiceIsNotTakenThroughTheCanInFrontOfIt) {
  // The access approach would push the standing can into the juice carton: that candidate has a
  // negative clearance and comes last. From above, the carton is lifted by 3 cm and pulled out
  // against the can (11.5 cm tall), which it drops off the board: an infinite-cost step either
  // way, decided by the simulation, not a stalled integrator.
  const Scene scene = scene_file("scenes/supermarket/lying_can.yaml");
  const Removed r = remove(scene, "juice");
  EXPECT_TRUE(has_infinite_cost(r.outcome.status)) << to_string(r.outcome.status);
  EXPECT_NE(r.outcome.status, OutcomeStatus::simulation_failed) << r.outcome.message;
  EXPECT_NE(r.outcome.grasp, "access");
}

// A box against the wall with a low block in front of its lower half.
const std::string kBlockedApproach = kWall + R"(
  - {name: box, box: {size: [0.10, 0.20, 0.20]}, mass: 1.0, pose: {xyz: [0.65, 0, 0.10]}}
  - {name: block, box: {size: [0.05, 0.10, 0.08]}, mass: 2.0, pose: {xyz: [0.574, 0, 0.04]}}
)";

TEST(GraspCandidates, AnApproachBlockedInSimulationFallsBackToTheNextCandidate) {
  // grasp_clearance −1 counts every candidate as clear, so the access centre comes first
  // although its paddle (z 5–15 cm) meets the block (8 cm tall): it pushes the block into the
  // box and the box into the wall, and the force on the paddle passes the 250 N limit before the
  // grasp. The next candidate, shifted up 5 cm (z 10–20 cm), clears the block.
  const Scene scene = scene_text(kBlockedApproach);
  SimulationSettings keep_order;
  keep_order.grasp_clearance = -1;
  const Removed fallback = remove(scene, "box", keep_order);
  ASSERT_EQ(fallback.outcome.attempts.size(), 1u) << fallback.outcome.grasp;
  EXPECT_EQ(fallback.outcome.attempts[0].grasp, "access");
  EXPECT_EQ(fallback.outcome.attempts[0].status, OutcomeStatus::gripper_blocked)
      << fallback.outcome.attempts[0].message;
  EXPECT_NE(fallback.outcome.grasp.find("shifted up 5.0 cm"), std::string::npos) << fallback.outcome.grasp;
  // Each attempt starts from the job's configuration, so the blocked one leaves no trace: the
  // outcome equals, to the bit, that of the default order, which ranks the blocked candidate
  // last and simulates the shifted one first.
  const Removed direct = remove(scene, "box");
  EXPECT_TRUE(direct.outcome.attempts.empty());
  EXPECT_EQ(direct.outcome.grasp, fallback.outcome.grasp);
  EXPECT_EQ(direct.outcome.status, fallback.outcome.status);
  EXPECT_EQ(direct.outcome.costs.weighted_swept_volume, fallback.outcome.costs.weighted_swept_volume);
}

}  // namespace
}  // namespace sda
