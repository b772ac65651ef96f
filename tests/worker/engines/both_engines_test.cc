// Tests worker/engines: when two engines agree on a removal, and `--engine both` taking the worse.
#include "worker/engines/both_engines.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/worker/engines/settle_and_remove.h"
#include "worker/engines/engine_agreement.h"

namespace sda {
namespace {

Outcome with(OutcomeStatus status, double cost) {
  Outcome o;
  o.status = status;
  o.costs = {0, 0, cost, cost};
  return o;
}

std::string differ(const Outcome& simbody, const Outcome& mujoco) {
  return disagreement({EngineKind::simbody, &simbody}, {EngineKind::mujoco, &mujoco}, CostKind::weighted_swept_volume,
                      2.0);
}

TEST(EngineAgreement, TheyAgreeWhenBothFailOrBothStayOnOneSideOfTheThreshold) {
  EXPECT_EQ(differ(with(OutcomeStatus::ok, 1.0), with(OutcomeStatus::ok, 1.9)), "");
  EXPECT_EQ(differ(with(OutcomeStatus::ok, 2.5), with(OutcomeStatus::ok, 9.0)), "");
  // Different failures are still both failures: both say the removal cannot be done.
  EXPECT_EQ(differ(with(OutcomeStatus::out_of_workspace, 0), with(OutcomeStatus::active_moved, 0)), "");
}

TEST(EngineAgreement, TheyDisagreeWhenOnlyOneFailsOrTheThresholdLiesBetween) {
  const std::string drop = differ(with(OutcomeStatus::ok, 1.0), with(OutcomeStatus::out_of_workspace, 0));
  EXPECT_NE(drop.find("simbody ok, weighted_swept_volume 1"), std::string::npos) << drop;
  EXPECT_NE(drop.find("mujoco out_of_workspace"), std::string::npos) << drop;
  EXPECT_NE(differ(with(OutcomeStatus::ok, 1.5), with(OutcomeStatus::ok, 2.5)), "");
}

TEST(EngineAgreement, ABudgetStoppedRunIsOnlyABoundAndIsNotFlagged) {
  EXPECT_EQ(differ(with(OutcomeStatus::exceeds_budget, 3.0), with(OutcomeStatus::ok, 1.0)), "");
}

TEST(BothEngines, ANodeCostsTheWorseOfTheTwoEngines) {
  // Pulling the front carton from under the leaning one pushes that one on each engine (c_w about
  // 3.9), but not by the same to the bit (they model contact differently): the combined cost is
  // the larger, and both engines' steps are counted.
  const Scene scene = scene_file("scenes/logistics/leaning_stack.yaml");
  const BothEnginesSimulator both(scene, SimulationSettings{}, 2.0);
  const Outcome settled = both.settle(perceived_configuration(scene));
  Job job;
  job.configuration = settled.child;
  job.active = scene.object_index("front");
  const Outcome s = make_simulator(EngineKind::simbody, scene)->simulate(job);
  job.engine = EngineKind::mujoco;
  const Outcome m = make_simulator(EngineKind::mujoco, scene)->simulate(job);
  ASSERT_EQ(s.status, OutcomeStatus::ok) << s.message;
  ASSERT_EQ(m.status, OutcomeStatus::ok) << m.message;
  ASSERT_NE(s.costs.weighted_swept_volume, m.costs.weighted_swept_volume) << "the test needs costs that differ";
  job.engine = EngineKind::simbody;  // what a plan's jobs carry; both engines run it anyway
  const Outcome worse = both.simulate(job);
  EXPECT_EQ(worse.costs.weighted_swept_volume, std::max(s.costs.weighted_swept_volume, m.costs.weighted_swept_volume));
  EXPECT_EQ(worse.stats.steps, s.stats.steps + m.stats.steps);
  EXPECT_EQ(worse.engine_disagreement, "");  // both are well above the threshold (2)
  EXPECT_EQ(both.simulations(), 1);
  EXPECT_EQ(both.disagreements(), 0);
}

}  // namespace
}  // namespace sda
