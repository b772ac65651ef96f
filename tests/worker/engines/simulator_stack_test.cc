// Tests worker/engines/simulator_stack.h, the simulator every program builds: locality only for
// the jobs that ask, robust samples for the jobs that carry them, and both engines with the
// reference engine alone underneath.
#include "worker/engines/simulator_stack.h"

#include <gtest/gtest.h>

#include "common/search/perceived_configuration.h"
#include "tests/worker/engines/settle_and_remove.h"
#include "worker/engines/both_engines.h"

namespace sda {
namespace {

// Two stacks of two cartons 1 m apart (tests/data/two_stacks.yaml); removes a_top.
Job top_of_one_stack(const Scene& scene, const Simulator& simulator, EngineKind engine) {
  Job job;
  job.configuration = simulator.settle(perceived_configuration(scene)).child;
  job.active = scene.object_index("a_top");
  job.engine = engine;
  return job;
}

TEST(SimulatorStack, LocalityOnlyForTheJobsThatAskForIt) {
  const Scene scene = load_scene(std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml");
  const SimulatorStack stack(scene, EngineChoice::mujoco);
  Job job = top_of_one_stack(scene, stack, EngineKind::mujoco);
  EXPECT_EQ(stack.simulate(job).stats.objects_simulated, 0);  // the whole configuration, no locality
  EXPECT_EQ(stack.locality().jobs, 0);
  job.local = true;
  // Lifting a_top reaches a_bottom, which bore it; the other stack is 1 m away, far beyond the
  // 2 cm margin: two of the four cartons are simulated.
  const Outcome local = stack.simulate(job);
  EXPECT_EQ(local.status, OutcomeStatus::ok) << local.message;
  EXPECT_EQ(local.stats.objects_simulated, 2);
  EXPECT_EQ(stack.locality().jobs, 1);
  EXPECT_EQ(stack.both(), nullptr);
}

TEST(SimulatorStack, ARobustJobsSamplesAreRunAndAPlainJobIsTheEngines) {
  const Scene scene = load_scene(std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml");
  const SimulatorStack stack(scene, EngineChoice::mujoco);
  Job job = top_of_one_stack(scene, stack, EngineKind::mujoco);
  const Outcome plain = stack.simulate(job);
  const Outcome engine = stack.reference().simulate(job);
  EXPECT_EQ(plain.costs.weighted_swept_volume, engine.costs.weighted_swept_volume);  // deterministic, one run
  job.sampling.samples = 3;
  job.sampling.noise = {0.001, 0.0};  // 1 mm: copies that come to rest (a copy that does not is left out)
  const Outcome sampled = stack.simulate(job);
  EXPECT_EQ(sampled.status, OutcomeStatus::ok) << sampled.message;
  // Three removals and two settles of the perturbed copies take more integrator steps than one.
  EXPECT_GT(sampled.stats.steps, 2 * plain.stats.steps);
}

TEST(SimulatorStack, BothEnginesSimulateEveryJobTwiceAndSettleAsSimbody) {
  const Scene scene = load_scene(std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml");
  const SimulatorStack stack(scene, EngineChoice::both, 2.0);
  ASSERT_NE(stack.both(), nullptr);
  const Job job = top_of_one_stack(scene, stack, EngineKind::simbody);
  const Outcome settled_here = stack.settle(perceived_configuration(scene));
  const Outcome settled_by_simbody = make_simulator(EngineKind::simbody, scene)->settle(perceived_configuration(scene));
  EXPECT_EQ(settled_here.child.poses[0].position, settled_by_simbody.child.poses[0].position);
  // Both engines run it, and the stack's outcome is the worse: from Simbody's rest, MuJoCo finds
  // a_top pushed before the grasp (active_moved, measured), where Simbody takes it out.
  Job mujoco_job = job;
  mujoco_job.engine = EngineKind::mujoco;
  const Outcome on_simbody = make_simulator(EngineKind::simbody, scene)->simulate(job);
  const Outcome on_mujoco = make_simulator(EngineKind::mujoco, scene)->simulate(mujoco_job);
  const Outcome both = stack.simulate(job);
  EXPECT_EQ(both.status, on_simbody.status == OutcomeStatus::ok ? on_mujoco.status : on_simbody.status);
  EXPECT_EQ(both.stats.steps, on_simbody.stats.steps + on_mujoco.stats.steps);
  EXPECT_EQ(stack.both()->simulations(), 1);
}

}  // namespace
}  // namespace sda
