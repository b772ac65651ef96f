// What removing an object does to the others, on every engine (worker/engines/engines.h): the
// same mechanics, the same expectations. Where an engine needs its own tolerance, the test says
// why (docs/physics-validation.md#engine-specific-tests).
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "common/scene/scene_loader.h"
#include "tests/worker/engines/settle_and_remove.h"

namespace sda {
namespace {

class Removal : public testing::TestWithParam<EngineKind> {
 protected:
  EngineKind engine() const { return GetParam(); }
  std::unique_ptr<EngineSimulator> make(const Scene& scene, const SimulationSettings& settings = {}) const {
    return make_simulator(engine(), scene, settings);
  }
  Outcome remove(const Scene& scene, const std::string& name, bool trajectories = false,
                 const SimulationSettings& settings = {}) const {
    return settle_and_remove(scene, name, settings, trajectories, engine()).outcome;
  }
};
using Physics = Removal;

// The paddle straight in at the access face's centre, and no other candidate: for what the paddle
// does to an object in its way. By default the candidates' order avoids such objects
// (grasp_planner_test.cc): grasp_clearance −1 counts every candidate as clear, which keeps the
// access centre first, and one attempt allows no fallback.
SimulationSettings access_centre_only() {
  SimulationSettings settings;
  settings.grasp_clearance = -1;
  settings.max_grasp_attempts = 1;
  return settings;
}

// Removing three_cartons' top carton from the poses as perceived, unsettled.
Job top_carton_as_perceived(const Scene& scene, EngineKind engine) {
  Job job;
  job.configuration = perceived_configuration(scene);
  job.active = scene.object_index("top");
  job.engine = engine;
  return job;
}

TEST_P(Removal, StackSettlesWhereItStands) {
  // Three cartons resting flush on each other and the floor are in equilibrium: settling moves
  // them by no more than the contact springs' compression (stiff: well under a millimetre).
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const auto simulator = make(scene);
  const Outcome settled = simulator->settle(perceived_configuration(scene));
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  for (std::size_t i = 0; i < settled.child.poses.size(); ++i)
    EXPECT_LT((settled.child.poses[i].position - scene.objects[i].pose.position).norm(), 2e-3);
}

TEST_P(Removal, RemovingTheTopCartonLeavesTheOthersAlone) {
  // Lifting the top carton off and pulling it out touches nothing else: the cartons below feel
  // only the loss of its weight (a spring rebound of fractions of a millimetre), so c_w ≈ 1.
  const Outcome out = remove(scene_file("scenes/examples/three_cartons.yaml"), "top");
  // Settling creep is under 0.4 mm (docs/simulation.md); 1 mm of shift on these 0.3 m cartons
  // would already read c_w ≈ 1.003. Measured: c_w 1.0002, pose shift under 0.1 mm.
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  EXPECT_GE(out.costs.weighted_swept_volume, 1.0);
  EXPECT_LT(out.costs.weighted_swept_volume, 1.002);
  EXPECT_LT(out.costs.pose_shift, 0.001);
  EXPECT_EQ(out.child.objects.size(), 2u);
}

TEST_P(Removal, RemovingTheBottomCartonDropsTheOthers) {
  // The gripper pulls the bottom carton out along a quintic whose peak acceleration stays below
  // μ g (0.6 · 9.81 m/s²), so static friction carries the middle carton (and the top one on it)
  // along with it, out of the container: the step ends when one of them leaves the workspace.
  const Outcome out = remove(scene_file("scenes/examples/three_cartons.yaml"), "bottom");
  EXPECT_EQ(out.status, OutcomeStatus::out_of_workspace) << to_string(out.status);
  // The two ride out together; which centre crosses the boundary first is a matter of
  // millimetres (measured: the middle one on Simbody, the top one on MuJoCo).
  EXPECT_TRUE(out.message.find("'middle' left the workspace") != std::string::npos ||
              out.message.find("'top' left the workspace") != std::string::npos)
      << out.message;
  EXPECT_GT(out.costs.pose_shift, 0.3);  // carried past the container's open side
}

// With finite drops a fall is priced by the energy it releases: fragility · (max(1, threshold) +
// m·g·h / E_ref), h from the centre where it stood to where it rests on the drop floor, lying on
// its flattest side (docs/costs.md#drops).
double expected_drop_cost(const Scene& scene, const Configuration& settled, int object, double rests_at) {
  const auto at = std::find(settled.objects.begin(), settled.objects.end(), object) - settled.objects.begin();
  const double floor = scene.drops.floor.value_or(scene.workspace.min.z());
  const double h = settled.poses[static_cast<std::size_t>(at)].position.z() - floor - rests_at;
  const SceneObject& o = scene.objects[static_cast<std::size_t>(object)];
  return o.fragility * (std::max(1.0, scene.planner.threshold) + o.mass * 9.81 * h / scene.drops.reference_energy);
}

TEST_P(Removal, WithFiniteDropsTheCartonsCarriedOutAreLostAtTheirFallsCostAndTheStepGoesOn) {
  // As above, the middle carton (and the top one on it) rides out with the bottom one; with finite
  // drops each that leaves the workspace is counted out of the pile at its fall's cost, and the
  // removal goes on until what is left rests. Whatever rode out, nothing else is left behind:
  // what did not fall is in the child, and the step costs its passive cost plus the falls'.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const Removed r = settle_and_remove(scene, "bottom", {}, false, engine(), DropPolicy::finite);
  const Outcome& out = r.outcome;
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  ASSERT_FALSE(out.dropped.empty());
  EXPECT_EQ(out.child.objects.size() + out.dropped.size(), 2u);
  for (const Drop& d : out.dropped) {
    SCOPED_TRACE(scene.objects[d.object].name);
    // The cartons are 0.3 m tall lying flat; their smallest half-extent is 0.15 m.
    const double half = std::get<BoxShape>(scene.objects[d.object].shape).size.minCoeff() / 2;
    EXPECT_NEAR(d.cost, expected_drop_cost(scene, r.settled, d.object, half), 1e-9);
    EXPECT_GE(d.cost, 2.0);  // the scene's threshold: a fall is at least significant
    // It is reported where it left the workspace (what the piles' certificate reads): outside the
    // workspace's box, within one sample's travel of it (it rides out at the gripper's 0.25 m/s
    // or falls at most a few m/s: well under 10 cm in a 10 ms sample).
    const Eigen::Vector3d& at = d.left_at.position;
    const Eigen::AlignedBox3d workspace(scene.workspace.min, scene.workspace.max);
    EXPECT_FALSE(workspace.contains(at)) << at.transpose();
    EXPECT_LT(workspace.exteriorDistance(at), 0.1) << at.transpose();
  }
  EXPECT_DOUBLE_EQ(out.cost(CostKind::weighted_swept_volume), out.costs.weighted_swept_volume + out.drop_cost());
}

// A narrow board (y ±0.13) with a box on it and a can at its side edge, in front of the box.
// `can` adds keys to the can's entry; `after` adds top-level keys.
std::string shelf_side(const std::string& can = "", const std::string& after = "") {
  return R"(name: shelf-side
environment:
  - {name: board, box: {size: [0.5, 0.26, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
workspace: {min: [-0.4, -0.6, 0.9], max: [0.8, 0.6, 1.6]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.3, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.5, 0, 1.1]}}
  - {name: can, cylinder: {radius: 0.033, length: 0.12}, mass: 0.4, )" +
         can + R"(pose: {xyz: [0.25, 0.105, 1.06]}}
)" + after;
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

TEST_P(Removal, WedgedBoxIsAPlanningFailure) {
  // A lip in front covers the whole access face and a lid lies 1 cm above the box: the paddle
  // cannot reach the front face without passing through the lip, nor the top through the lid.
  const Outcome out = remove(scene_text(kWedged), "box");
  EXPECT_EQ(out.status, OutcomeStatus::planning_failure);
  // Every candidate is rejected, the tilted, rolled and shifted ones too.
  EXPECT_NE(out.message.find("the gripper hits 'lip' approaching: access"), std::string::npos) << out.message;
  EXPECT_NE(out.message.find("the gripper hits 'lid' approaching: top"), std::string::npos) << out.message;
}

TEST_P(Removal, AJobThatThrowsIsAFailedOutcomeNotACrash) {
  // Weights of 1e300 scale the weighted swept volume's points past what the exact hull takes:
  // the cost tracker throws. That used to escape the simulator and end a farm worker; it is
  // this job's simulation_failed, with the reason, and the passive objects where they were.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const auto simulator = make(scene);
  Job job = top_carton_as_perceived(scene, engine());
  job.weights = {1e300, 1e300, 1e300, 1e300, 1e300, 1e300};
  const Outcome out = simulator->simulate(job);
  EXPECT_EQ(out.status, OutcomeStatus::simulation_failed);
  EXPECT_FALSE(out.message.empty());
  EXPECT_EQ(out.child.objects.size(), 2u);
}

TEST_P(Removal, AJobForTheOtherEngineIsRefused) {
  // One plan, one engine: a job that asks for the other engine fails, naming both, and
  // simulates nothing.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  Job job = top_carton_as_perceived(scene, engine());
  job.engine = engine() == EngineKind::simbody ? EngineKind::mujoco : EngineKind::simbody;
  const Outcome out = make(scene)->simulate(job);
  EXPECT_EQ(out.status, OutcomeStatus::simulation_failed);
  EXPECT_NE(out.message.find("asks for " + std::string(to_string(job.engine)) + ", and this simulator runs " +
                             std::string(to_string(engine()))),
            std::string::npos)
      << out.message;
  EXPECT_EQ(out.stats.steps, 0);
}

TEST_P(Removal, ARemovalPastTheActionTimeCapIsRefusedBeforeItRuns) {
  // The top carton's path at 0.25 m/s reaches its release after more than 1 s (a lift, then
  // about 1 m of extraction), so a 1 s cap refuses it without simulating a step.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  SimulationSettings settings;
  settings.max_action_time = 1.0;
  const auto simulator = make(scene, settings);
  const Outcome out = simulator->simulate(top_carton_as_perceived(scene, engine()));
  EXPECT_EQ(out.status, OutcomeStatus::simulation_failed);
  EXPECT_NE(out.message.find("s cap"), std::string::npos) << out.message;
  EXPECT_EQ(out.stats.steps, 0);
}

TEST_P(Removal, ReleaseDoesNotThrowTheActiveObject) {
  // The path ends at rest and the paddle never touches the active object, so after the grasp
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

TEST_P(Removal, GraspedObjectMovesRigidlyWithTheGripper) {
  // From the grasp to the release the carton is held where it was grasped: its offset from the
  // translating gripper and its orientation stay fixed (to rounding), while the gripper carries
  // it well over a metre out of the container.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const Outcome out = remove(scene, "top", true);
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  const auto& carton = out.trajectories[scene.object_index("top")].poses;
  const auto& gripper = out.gripper_trajectory;
  const auto first = static_cast<std::size_t>(out.grasp_time / out.record_interval) + 1;
  const auto last = static_cast<std::size_t>(out.release_time / out.record_interval);
  ASSERT_LT(last, carton.size());
  const Eigen::Vector3d offset = carton[first].position - gripper[first].position;
  for (std::size_t k = first; k <= last; ++k) {
    EXPECT_LT((carton[k].position - gripper[k].position - offset).norm(), 1e-9) << "sample " << k;
    EXPECT_LT(carton[k].orientation.angularDistance(carton[first].orientation), 1e-9) << "sample " << k;
  }
  EXPECT_GT((gripper[last].position - gripper[first].position).norm(), 1.0);
}

TEST_P(Removal, OutcomesAreBitIdenticalAcrossRunsAndThreads) {
  // Each call builds its own system; Simbody is deterministic, so the same job must give the
  // same bits every time, on any thread, while another simulation runs beside it.
  // The job is the top carton's full removal: approach, grasp, carry, release and rest, with
  // trajectories, so every phase and every field is compared.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const auto simulator = make(scene);
  Job job = top_carton_as_perceived(scene, engine());
  job.record_trajectories = true;
  const Outcome first = simulator->simulate(job);
  ASSERT_EQ(first.status, OutcomeStatus::ok) << first.message;
  ASSERT_GT(first.stats.simulated_time, first.release_time);  // it ran past the release
  Outcome a, b;
  std::thread ta([&] { a = simulator->simulate(job); });
  std::thread tb([&] { b = simulator->simulate(job); });
  ta.join();
  tb.join();
  const auto same_poses = [](const std::vector<Pose>& x, const std::vector<Pose>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].position != y[i].position || x[i].orientation.coeffs() != y[i].orientation.coeffs()) return false;
    return true;
  };
  for (const Outcome* o : {&a, &b}) {
    EXPECT_EQ(o->status, first.status);
    EXPECT_EQ(o->costs.pose_shift, first.costs.pose_shift);
    EXPECT_EQ(o->costs.path_length, first.costs.path_length);
    EXPECT_EQ(o->costs.swept_volume, first.costs.swept_volume);
    EXPECT_EQ(o->costs.weighted_swept_volume, first.costs.weighted_swept_volume);
    EXPECT_EQ(o->stats.steps, first.stats.steps);
    EXPECT_EQ(o->stats.simulated_time, first.stats.simulated_time);
    EXPECT_EQ(o->child.objects, first.child.objects);
    EXPECT_TRUE(same_poses(o->child.poses, first.child.poses));
    ASSERT_EQ(o->trajectories.size(), first.trajectories.size());
    for (std::size_t i = 0; i < first.trajectories.size(); ++i)
      EXPECT_TRUE(same_poses(o->trajectories[i].poses, first.trajectories[i].poses)) << "trajectory " << i;
    EXPECT_TRUE(same_poses(o->gripper_trajectory, first.gripper_trajectory));
  }
}

TEST_P(Removal, OutcomesAreBitIdenticalAcrossProcesses) {
  // A farm's workers are other processes, often on other machines of the same build: a child
  // process simulates the same job and sends back every final pose's bits and every cost, which
  // must equal this process's to the bit.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const auto simulator = make(scene);
  const Job job = top_carton_as_perceived(scene, engine());
  const auto bits = [](const Outcome& o) {
    std::vector<double> v{o.costs.pose_shift, o.costs.path_length, o.costs.swept_volume, o.costs.weighted_swept_volume,
                          static_cast<double>(o.stats.steps)};
    for (const Pose& p : o.child.poses) {
      v.insert(v.end(), {p.position.x(), p.position.y(), p.position.z()});
      v.insert(v.end(), {p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z()});
    }
    return v;
  };
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the child: simulate, write the bits, leave without running gtest's exit
    close(pipe_fds[0]);
    const std::vector<double> v = bits(simulator->simulate(job));
    const auto size = static_cast<ssize_t>(v.size() * sizeof(double));
    _exit(write(pipe_fds[1], v.data(), static_cast<std::size_t>(size)) == size ? 0 : 1);
  }
  close(pipe_fds[1]);
  const std::vector<double> here = bits(simulator->simulate(job));
  std::vector<double> there(here.size() + 1, 0);
  std::size_t got = 0;
  for (ssize_t n;
       (n = read(pipe_fds[0], reinterpret_cast<char*>(there.data()) + got, there.size() * sizeof(double) - got)) > 0;)
    got += static_cast<std::size_t>(n);
  close(pipe_fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_EQ(got, here.size() * sizeof(double));
  there.pop_back();
  EXPECT_EQ(std::memcmp(here.data(), there.data(), got), 0) << "the child process's outcome differs";
}

TEST_P(Removal, BudgetStopsTheSimulationEarlyWithALowerBound) {
  // Removing the middle carton disturbs the top one a lot (c_w ≫ 1.5); with a budget of 1.5
  // the run stops as soon as the running c_w passes it, which only ever grows.
  const Scene scene = scene_file("scenes/examples/three_cartons.yaml");
  const auto simulator = make(scene);
  Job job;
  job.configuration = perceived_configuration(scene);
  job.active = scene.object_index("middle");
  job.engine = engine();
  job.budget = 1.5;
  const Outcome out = simulator->simulate(job);
  ASSERT_EQ(out.status, OutcomeStatus::exceeds_budget) << to_string(out.status);
  EXPECT_GT(out.costs.weighted_swept_volume, 1.5);
  job.budget = std::numeric_limits<double>::infinity();
  const Outcome full = simulator->simulate(job);
  EXPECT_LT(out.stats.simulated_time, full.stats.simulated_time);
}

}  // namespace
}  // namespace sda

namespace sda {
namespace {

const std::string kFloorScene = R"(name: floor-scene
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.0}}
workspace: {min: [-0.6, -0.8, -0.02], max: [1.05, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
objects:
)";

TEST_P(Physics, PyramidBridgeStaysWhenTakenFirstAndDropsWhenABaseGoes) {
  // A 0.6 m beam bridges two cubes 0.3 m apart (centres 0.32 m apart). Taken first, nothing
  // else is touched (c_w ≈ 1). Pulling a base out removes one of the beam's two supports; its
  // centre of mass is then over empty space and it tips down by up to 0.3 m: with z weighted 2
  // that is far above c_w 2 (or it leaves the workspace).
  const Scene pyramid = scene_text(kFloorScene + R"(
  - {name: left, box: {size: [0.3, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, -0.16, 0.15]}}
  - {name: right, box: {size: [0.3, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0.16, 0.15]}}
  - {name: bridge, box: {size: [0.3, 0.62, 0.1]}, mass: 2, pose: {xyz: [0.6, 0, 0.35]}}
)");
  const Outcome bridge_first = remove(pyramid, "bridge");
  ASSERT_EQ(bridge_first.status, OutcomeStatus::ok) << bridge_first.message;
  EXPECT_LT(bridge_first.costs.weighted_swept_volume, 1.002);  // measured 1.0003: settling creep only
  const Outcome base_first = remove(pyramid, "left");
  // The beam tips off the right cube and lands on the floor: its centre drops from 0.35 m to
  // about 0.05-0.15 m, so the pose shift is at least 0.2 m and c_w far above 2.
  ASSERT_EQ(base_first.status, OutcomeStatus::ok) << base_first.message;
  EXPECT_GT(base_first.costs.pose_shift, 0.2);
  EXPECT_GT(base_first.costs.weighted_swept_volume, 2);
}

// A perception 4 mm too close: two 0.3 m cartons side by side on the floor, sharing 4 mm along
// x, the left one also 3 mm into the floor. Pushed apart by geometry first (depenetration.h),
// each moves (4 − 0.25) / 2 mm along x, and the left one up 2.75 mm, and they rest there: at
// 0.25 mm of overlap the contact pushes gently, and friction holds each where it is. (Settled as
// perceived, MuJoCo's contact threw them 46 mm apart; Simbody's over-damped settle, 1.6 mm.)
TEST_P(Physics, APerceptionWithNeighboursInsideEachOtherIsPushedApartNotThrown) {
  const Scene scene = scene_text(kFloorScene + R"(
  - {name: left, box: {size: [0.3, 0.3, 0.3]}, mass: 5, pose: {xyz: [0.5, 0, 0.15]}}
  - {name: right, box: {size: [0.3, 0.3, 0.3]}, mass: 5, pose: {xyz: [0.8, 0, 0.15]}}
)");
  Configuration perceived = perceived_configuration(scene);
  perceived.poses[0].position += Eigen::Vector3d(0.002, 0, -0.003);
  perceived.poses[1].position.x() -= 0.002;
  const Outcome settled = make(scene)->settle(perceived);
  ASSERT_EQ(settled.status, OutcomeStatus::ok) << settled.message;
  const double apart = (0.004 - 0.00025) / 2;
  EXPECT_NEAR(settled.child.poses[0].position.x(), 0.502 - apart, 5e-4);
  EXPECT_NEAR(settled.child.poses[1].position.x(), 0.798 + apart, 5e-4);
  for (const Pose& p : settled.child.poses) EXPECT_NEAR(p.position.z(), 0.15, 5e-4);
}

const std::string kShelf = R"(name: shelf
environment:
  - {name: board, box: {size: [0.5, 1.0, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}
workspace: {min: [-0.4, -0.6, 0.9], max: [0.8, 0.6, 1.6]}
access: {direction: [-1, 0, 0]}
objects:
)";

std::string box_on_shelf(double overhang) {
  // The board's front edge is at x = 0.2; a 0.3 m long box whose front overhangs it by `overhang`.
  return kShelf + "  - {name: box, box: {size: [0.3, 0.2, 0.2]}, mass: 1, pose: {xyz: [" +
         std::to_string(0.2 + 0.15 - overhang) + ", 0, 1.1]}}\n";
}

TEST_P(Physics, BoxOverhangingAShelfEdgeStaysBelowHalfAndFallsAbove) {
  // A uniform box tips over an edge when its centre of mass passes it: at half its length
  // (0.15 m here). Contact on a meshed board tips a little early (docs/simulation.md: 0.13–0.14 m
  // at this resolution), so test well inside each side: 0.08 m stays, 0.22 m falls.
  const Scene stays = scene_text(box_on_shelf(0.08));
  const auto s1 = make(stays);
  const Outcome rest = s1->settle(perceived_configuration(stays));
  EXPECT_EQ(rest.status, OutcomeStatus::ok) << rest.message;
  EXPECT_LT((rest.child.poses[0].position - stays.objects[0].pose.position).norm(), 0.005);
  const Scene falls = scene_text(box_on_shelf(0.22));
  const auto s2 = make(falls);
  const Outcome fall = s2->settle(perceived_configuration(falls));
  EXPECT_EQ(fall.status, OutcomeStatus::unstable_start) << "moved only to " << fall.child.poses[0].position.transpose();
  EXPECT_NE(fall.message.find("'box' left the workspace while settling"), std::string::npos) << fall.message;
}

TEST_P(Physics, CanInFrontOfTheBoxIsPushedIntoIt) {
  // The paddle (z 1.05–1.15 at the box's mid-height) sweeps in from the open side towards the
  // box; a 12 cm can standing squarely in that corridor is pushed ahead of it into the box,
  // which it then shoves: the can moves, or the active object is pushed before the grasp.
  const Scene scene = scene_text(kShelf + R"(
  - {name: box, box: {size: [0.3, 0.2, 0.2]}, mass: 1, pose: {xyz: [0.45, 0, 1.1]}}
  - {name: can, cylinder: {radius: 0.033, length: 0.12}, mass: 0.4, pose: {xyz: [0.24, 0.03, 1.06]}}
)");
  // The paddle drives the can into the box's front face before it gets there itself, so the box
  // is shoved more than 1 cm before the grasp (active_moved), and the can with it.
  const Outcome out = remove(scene, "box", false, access_centre_only());
  EXPECT_EQ(out.status, OutcomeStatus::active_moved) << to_string(out.status) << ": " << out.message;
  EXPECT_GT(out.costs.pose_shift, 0.01) << "the can did not move";
}

TEST_P(Physics, CanAtTheShelfsSideEdgeInTheApproachPathFallsOff) {
  // The paddle spans y ±0.08; a can of radius 0.033 at y = 0.105 overlaps it by 8 mm, so the
  // paddle's corner strikes it off-centre. The contact normal, from the corner towards the can's
  // axis, points mostly sideways (+y), and the board's side edge is only 2.5 cm away (y = 0.13):
  // the can is knocked off the shelf and leaves the workspace, whose floor is above the ground.
  const Scene scene = scene_text(shelf_side());
  const Outcome out = remove(scene, "box", false, access_centre_only());
  EXPECT_EQ(out.status, OutcomeStatus::out_of_workspace) << out.message << " pose shift " << out.costs.pose_shift;
  EXPECT_NE(out.message.find("'can'"), std::string::npos) << out.message;
}

TEST_P(Physics, WithFiniteDropsACanKnockedOffAShelfCostsItsFallToTheFloorTimesItsFragility) {
  // The same strike, on a shelf whose drop floor is the shop's (z = 0) and a can marked three
  // times as fragile: the can falls from its centre at 1.06 m to lying on its side, its centre
  // at its radius (0.033 m), releasing 0.4 kg · g · 1.027 m. Its cost is 3 · (2 + 0.4 · 1.027)
  // = 7.2324 against the 9.81 J reference, and nothing is left to disturb: the step is the fall.
  const Scene scene = scene_text(shelf_side("fragility: 3, ", "drops: {floor: 0}\n"));
  const Removed r = settle_and_remove(scene, "box", access_centre_only(), false, engine(), DropPolicy::finite);
  const Outcome& out = r.outcome;
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  ASSERT_EQ(out.dropped.size(), 1u);
  EXPECT_EQ(out.dropped[0].object, scene.object_index("can"));
  EXPECT_TRUE(out.child.objects.empty());
  // Settling moves the can by well under a millimetre: the fall is 1.027 m to that.
  EXPECT_NEAR(out.dropped[0].fall_height, 1.06 - 0.033, 1e-3);
  EXPECT_NEAR(out.dropped[0].cost, 3 * (2 + 0.4 * 1.027), 3 * 0.4 * 1e-3);
  EXPECT_NEAR(out.dropped[0].cost, expected_drop_cost(scene, r.settled, out.dropped[0].object, 0.033), 1e-9);
  EXPECT_DOUBLE_EQ(out.cost(CostKind::weighted_swept_volume), out.dropped[0].cost);
}

TEST_P(Physics, PassiveBoxInTheApproachPathIsPushed) {
  // A 10 cm cube stands between the open side and the active box's front face (x 0.2–0.3,
  // face at x = 0.4). The paddle must end touching that face, so it sweeps through the cube's
  // place: the cube is pushed at least 0.1 m, or jammed into the active box and pushes it.
  const Scene scene = scene_text(kFloorScene + R"(
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 4, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: cube, box: {size: [0.1, 0.1, 0.1]}, mass: 0.5, pose: {xyz: [0.25, 0, 0.05]}}
)");
  // Measured: the cube ends wedged between the paddle and the box and is carried out with them,
  // so the step ends as it leaves the workspace. Either way it moved far more than 0.1 m.
  const Outcome out = remove(scene, "box", false, access_centre_only());
  EXPECT_EQ(out.status, OutcomeStatus::out_of_workspace) << to_string(out.status) << ": " << out.message;
  EXPECT_NE(out.message.find("'cube'"), std::string::npos) << out.message;
  EXPECT_GT(out.costs.pose_shift, 0.1);
  // Nothing here is jammed: friction on the 0.5 kg cube (2.5 N) and the box's weight while it is
  // lifted (39 N) stay far below the default 250 N limit, so the gripper is not stopped.
  EXPECT_LT(out.stats.peak_gripper_force, 250);
}

// A 20 cm block stands between the open side and a box pressed against the back wall, across
// the paddle's whole height (z 0.10-0.20); the gripper stops at `limit` newtons.
Outcome shove_into_jammed_pile(EngineKind engine, const std::string& limit) {
  const Scene scene = scene_text(R"(name: jammed
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
  - {name: back_wall, plane: {normal: [-1, 0, 0], offset: -1.0}}
workspace: {min: [-0.6, -0.8, -0.02], max: [1.05, 0.8, 1.5]}
access: {direction: [-1, 0, 0]}
gripper: {force_limit: )" + limit +
                                 R"(}
objects:
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 4, pose: {xyz: [0.8, 0, 0.15]}}
  - {name: block, box: {size: [0.1, 0.1, 0.2]}, mass: 1, pose: {xyz: [0.5, 0, 0.1]}}
)");
  return settle_and_remove(scene, "box", access_centre_only(), false, engine).outcome;
}

TEST_P(Physics, AGripperShovingIntoAJammedPileIsBlocked) {
  // Sliding the block costs friction, μd·m·g = 0.5 · 1 · 9.81 = 4.9 N (measured 11 N on the
  // paddle), until it meets the box. From there it meets the wall, not friction: the force grows with the paddle's
  // travel into the block (3e5 Pa foundations) and passes the default 250 N, and stays there, before the paddle reaches
  // the box. A robot stops; the status is gripper_blocked, the cost infinite.
  const Outcome blocked = shove_into_jammed_pile(engine(), "250");
  EXPECT_EQ(blocked.status, OutcomeStatus::gripper_blocked) << to_string(blocked.status) << ": " << blocked.message;
  EXPECT_NE(blocked.message.find("past its 250 N limit"), std::string::npos) << blocked.message;
  EXPECT_GT(blocked.stats.peak_gripper_force, 250);
  EXPECT_LT(blocked.stats.simulated_time, blocked.grasp_time) << "a blocked approach ends before the grasp";
  EXPECT_TRUE(std::isinf(blocked.cost(CostKind::weighted_swept_volume)));
  // It is the limit that stops it: a far stronger gripper shoves on, past 250 N, until the box
  // behind the block is pushed before the grasp. Jammed, the contacts are near-rigid on both
  // engines (MuJoCo's constraints have a 2 ms time constant; Simbody's point contact rests at
  // 10 µm), so the force leaps by kilonewtons within a sample (measured 32 kN at the 250 N limit
  // on MuJoCo, 2.9 kN past a 2,500 N one on Simbody). The stronger gripper holds 1 MN.
  const Outcome shoved = shove_into_jammed_pile(engine(), "1000000");
  EXPECT_NE(shoved.status, OutcomeStatus::gripper_blocked) << shoved.message;
  EXPECT_GT(shoved.stats.peak_gripper_force, 250);
  EXPECT_GT(shoved.stats.simulated_time, blocked.stats.simulated_time);
}

TEST_P(Physics, PanelLeaningOnTheActiveBoxFallsWhenItIsPulledOut) {
  // A 0.5 m panel leans at 15° on the box's top edge (its inner face through y = 0.15,
  // z = 0.3). Without the box its weight's moment about the bottom edge is unbalanced: it falls
  // flat, its top dropping ~0.45 m and turning 75°, far above c_w 2.
  const Scene scene = scene_text(kFloorScene + R"(
  - {name: box, box: {size: [0.4, 0.3, 0.3]}, mass: 4, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: panel, box: {size: [0.3, 0.02, 0.5]}, mass: 1, pose: {xyz: [0.6, 0.1754, 0.2441], rpy_deg: [15, 0, 0]}}
)");
  // Falling flat moves its centre from z 0.24 m to about 0.01 m and sideways by about 0.2 m:
  // a pose shift of at least 0.2 m, whether it then rests or is dragged out with the box
  // (measured: out of the workspace, 'panel' named).
  const Outcome out = remove(scene, "box");
  EXPECT_TRUE(out.status == OutcomeStatus::out_of_workspace || out.status == OutcomeStatus::ok)
      << to_string(out.status) << ": " << out.message;
  EXPECT_GT(out.costs.pose_shift, 0.2);
  EXPECT_GT(out.costs.weighted_swept_volume, 2);
}

constexpr double kSlope = 15 * M_PI / 180;

// A can standing on a 15° slope through the origin.
std::string can_on_slope(double radius, double length) {
  const double half = length / 2;
  std::ostringstream y;
  y << "name: slope\nenvironment:\n  - {name: slope, plane: {normal: [" << std::sin(kSlope) << ", 0, "
    << std::cos(kSlope)
    << "], offset: 0}}\nworkspace: {min: [-1, -1, -1], max: [1, 1, 1]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n"
    << "  - {name: can, cylinder: {radius: " << radius << ", length: " << length << "}, mass: 0.4, pose: {xyz: ["
    << half * std::sin(kSlope) << ", 0, " << half * std::cos(kSlope) << "], rpy_deg: [0, 15, 0]}}\n";
  return y.str();
}

// Angle [°] between the can's axis and the slope's normal after settling.
double tilt_after_settling(EngineKind engine, const std::string& scene_yaml) {
  const Scene scene = scene_text(scene_yaml);
  const Outcome settled = make_simulator(engine, scene)->settle(perceived_configuration(scene));
  const Eigen::Vector3d normal(std::sin(kSlope), 0, std::cos(kSlope));
  const Eigen::Vector3d axis = settled.child.poses[0].orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(axis.dot(normal), -1.0, 1.0)) * 180 / M_PI;
}

TEST_P(Physics, ShortCanStandsOnASlopeWhereATallOneTips) {
  // A can tips once the vertical through its centre of mass leaves its base, at
  // atan(r / (L/2)): 33.7° for r 4 cm, L 12 cm; 11.3° for r 2 cm, L 20 cm. Friction 0.6 holds
  // both on 15° (slip at 31°), so the first stands and the second falls. The model tips early
  // (measured: the short can between 20° and 24°, with this mesh and with Simbody's own), and a
  // cap of plain fan triangles would carry it at 2/3 r only: 15° keeps clear of both.
  // Regularised friction creeps (docs/simulation.md), so this checks the tilt, not rest.
  EXPECT_LT(tilt_after_settling(engine(), can_on_slope(0.04, 0.12)), 3.0);
  EXPECT_GT(tilt_after_settling(engine(), can_on_slope(0.02, 0.2)), 45.0);
}

TEST_P(Physics, MeshObjectsTouchAndRest) {
  // A mesh carton (the unit cube file scaled to 0.2 m) rests where it is put and leaves when
  // taken. On Simbody it sits on a box carton: mesh–mesh and mesh–plane contact both carry load.
  // MuJoCo 2.2 meets a mesh and a box (or two meshes) at one contact point, so a mesh carton on
  // a box rocks and never rests (docs/physics-validation.md#engine-specific-tests): there it
  // stands on the floor beside the box, mesh–plane contact alone, its centre at half its size.
  const bool on_box = engine() == EngineKind::simbody;
  const double z = on_box ? 0.4 : 0.1;  // [m] the base's top (0.3) or the floor, plus 0.1
  const Scene scene = scene_text(kFloorScene + std::string(R"(
  - {name: base, box: {size: [0.3, 0.3, 0.3]}, mass: 3, pose: {xyz: [0.6, 0, 0.15]}}
  - {name: top, mesh: {file: unit_cube.stl, scale: 0.2}, mass: 1, pose: {xyz: [)") +
                                 (on_box ? "0.6, 0, 0.4" : "0.6, 0.4, 0.1") + "]}}\n");
  const auto simulator = make(scene);
  const Outcome rest = simulator->settle(perceived_configuration(scene));
  ASSERT_EQ(rest.status, OutcomeStatus::ok) << rest.message;
  EXPECT_LT(std::abs(rest.child.poses[1].position.z() - z), 0.005);  // held up where it was put
  const Outcome out = remove(scene, "top");
  ASSERT_EQ(out.status, OutcomeStatus::ok) << out.message;
  EXPECT_LT(out.costs.weighted_swept_volume, 1.002);  // the base is left alone
}

INSTANTIATE_TEST_SUITE_P(Engines, Removal, testing::ValuesIn(kAllEngineKinds), engine_name);
INSTANTIATE_TEST_SUITE_P(Engines, Physics, testing::ValuesIn(kAllEngineKinds), engine_name);

}  // namespace
}  // namespace sda
