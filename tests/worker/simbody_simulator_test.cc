// Tests worker/simbody_simulator.h with real Simbody: what removing an object does to the others.
#include "worker/simbody_simulator.h"

#include <gtest/gtest.h>

#include <thread>

#include "common/scene_loader.h"

namespace sda {
namespace {

Scene scene_file(const std::string& relative) { return load_scene(std::string(SDA_SOURCE_DIR) + "/" + relative); }

Scene scene_text(const std::string& yaml) { return parse_scene(yaml, "inline.yaml", SDA_TEST_DATA_DIR); }

Outcome remove(const Scene& scene, const std::string& name, bool trajectories = false) {
  const SimbodySimulator simulator(scene);
  const Outcome settled = simulator.settle(perceived_configuration(scene));
  EXPECT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  Job job;
  job.configuration = settled.child;
  job.active = scene.object_index(name);
  job.record_trajectories = trajectories;
  return simulator.simulate(job);
}

TEST(SimbodySimulator, StackSettlesWhereItStands) {
  // Three cartons resting flush on each other and the floor are in equilibrium: settling moves
  // them by no more than the contact springs' compression (stiff: well under a millimetre).
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const SimbodySimulator simulator(scene);
  const Outcome settled = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  for (std::size_t i = 0; i < settled.child.poses.size(); ++i)
    EXPECT_LT((settled.child.poses[i].position - scene.objects[i].pose.position).norm(), 2e-3);
}

TEST(SimbodySimulator, RemovingTheTopCartonLeavesTheOthersAlone) {
  // Lifting the top carton off and pulling it out touches nothing else: the cartons below feel
  // only the loss of its weight (a spring rebound of fractions of a millimetre), so c_w ≈ 1.
  const Outcome out = remove(scene_file("scenes/examples/three_cartons.yaml"), "top");
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  EXPECT_LT(out.costs.weighted_swept_volume, 1.1);
  EXPECT_LT(out.costs.pose_shift, 0.005);
  EXPECT_EQ(out.child.objects.size(), 2u);
}

TEST(SimbodySimulator, RemovingTheBottomCartonDropsTheOthers) {
  // Pulling the bottom carton out from under two others takes their support away: they drop
  // ~0.3 m (c_w with z weighted 2 is then far above 2) or ride out of the workspace on it.
  const Outcome out = remove(scene_file("scenes/examples/three_cartons.yaml"), "bottom");
  EXPECT_TRUE(out.status == OutcomeStatus::out_of_workspace || out.costs.weighted_swept_volume > 2)
      << to_string(out.status) << " c_w " << out.costs.weighted_swept_volume;
}

const std::string kWedged = R"(name: wedged
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: lip, box: {size: [0.05, 1.0, 0.35]}, pose: {xyz: [0.37, 0, 0.175]}}
  - {name: lid, box: {size: [1.0, 1.0, 0.05]}, pose: {xyz: [0.6, 0, 0.335]}}
workspace: {min: [-0.5, -0.6, -0.02], max: [1.2, 0.6, 1.0]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 2, pose: {xyz: [0.6, 0, 0.15]}}
)";

TEST(SimbodySimulator, WedgedBoxIsAPlanningFailure) {
  // A lip in front covers the whole access face and a lid lies 1 cm above the box: the paddle
  // cannot reach the front face without passing through the lip, nor the top through the lid.
  const Outcome out = remove(scene_text(kWedged), "box");
  EXPECT_EQ(out.status, OutcomeStatus::planning_failure);
  EXPECT_NE(out.message.find("access: the gripper hits 'lip'"), std::string::npos) << out.message;
  EXPECT_NE(out.message.find("top: the gripper hits 'lid'"), std::string::npos) << out.message;
}

TEST(SimbodySimulator, ReleaseDoesNotThrowTheActiveObject) {
  // The path ends at rest and the paddle never touches the active object, so after the weld
  // lets go only gravity acts: the carton falls straight down. In its first 0.1 s (a 5 cm fall,
  // before it lands) it may not move sideways by more than a millimetre.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const Outcome out = remove(scene, "top", true);
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  const auto& traj = out.trajectories[scene.object_index("top")].poses;
  const std::size_t release = static_cast<std::size_t>(out.release_time / out.record_interval) + 1;
  ASSERT_LT(release + 10, traj.size());
  const Eigen::Vector3d sideways = traj[release + 10].position - traj[release].position;
  EXPECT_LT(std::hypot(sideways.x(), sideways.y()), 1e-3);
  EXPECT_LT(sideways.z(), -0.02);  // it is falling: ½ g t² ≈ 4.9 cm after 0.1 s
}

TEST(SimbodySimulator, OutcomesAreBitIdenticalAcrossRunsAndThreads) {
  // Each call builds its own system; Simbody is deterministic, so the same job must give the
  // same bits every time, on any thread, while another simulation runs beside it.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const SimbodySimulator simulator(scene);
  Job job;
  job.configuration = perceived_configuration(scene);
  job.active = scene.object_index("middle");
  const Outcome first = simulator.simulate(job);
  Outcome a, b;
  std::thread ta([&] { a = simulator.simulate(job); });
  std::thread tb([&] { b = simulator.simulate(job); });
  ta.join();
  tb.join();
  for (const Outcome* o : {&a, &b}) {
    EXPECT_EQ(o->status, first.status);
    EXPECT_EQ(o->costs.weighted_swept_volume, first.costs.weighted_swept_volume);
    EXPECT_EQ(o->costs.path_length, first.costs.path_length);
    EXPECT_EQ(o->stats.steps, first.stats.steps);
    ASSERT_EQ(o->child.poses.size(), first.child.poses.size());
    for (std::size_t i = 0; i < first.child.poses.size(); ++i) {
      EXPECT_EQ(o->child.poses[i].position, first.child.poses[i].position);
      EXPECT_EQ(o->child.poses[i].orientation.coeffs(), first.child.poses[i].orientation.coeffs());
    }
  }
}

TEST(SimbodySimulator, BudgetStopsTheSimulationEarlyWithALowerBound) {
  // Removing the middle carton disturbs the top one a lot (c_w ≫ 1.5); with a budget of 1.5
  // the run stops as soon as the running c_w passes it, which only ever grows.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const SimbodySimulator simulator(scene);
  Job job;
  job.configuration = perceived_configuration(scene);
  job.active = scene.object_index("middle");
  job.budget = 1.5;
  const Outcome out = simulator.simulate(job);
  ASSERT_EQ(out.status, OutcomeStatus::exceeds_budget) << to_string(out.status);
  EXPECT_GT(out.costs.weighted_swept_volume, 1.5);
  job.budget = std::numeric_limits<double>::infinity();
  const Outcome full = simulator.simulate(job);
  EXPECT_LT(out.stats.simulated_time, full.stats.simulated_time);
}

}  // namespace
}  // namespace sda
