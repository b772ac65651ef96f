// Tests worker/farm/live_bounds.h and its use by the Simbody simulator: a bound that arrives while a
// simulation runs stops it early (exceeds_budget), as one known at the start would.
#include "worker/farm/live_bounds.h"
#include "common/search/perceived_configuration.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "common/scene/scene_loader.h"
#include "worker/simbody/simbody_simulator.h"

namespace sda {
namespace {

TEST(LiveBounds, OnlyALowerLimitTightensTheBudget) {
  LiveBounds bounds;
  const auto budget = bounds.budget("plan", 2.0);
  EXPECT_TRUE(std::isinf(budget()));  // no limit known yet
  bounds.update("plan", 5.0);
  EXPECT_DOUBLE_EQ(budget(), 3.0);
  bounds.update("plan", 7.0);  // a higher limit is stale news
  EXPECT_DOUBLE_EQ(budget(), 3.0);
  bounds.update("plan", -1.0);  // "none yet" never loosens it either
  EXPECT_DOUBLE_EQ(budget(), 3.0);
  bounds.update("other", 1.0);
  EXPECT_DOUBLE_EQ(budget(), 3.0);
}

TEST(LiveBounds, ABoundArrivingMidSimulationStopsIt) {
  // Pulling the middle of three stacked cartons drops the top one: its swept volume alone takes
  // c_w well past 2 (simbody_simulator_test). A budget of 1.05, known only after the first few
  // budget checks (0.1 s apart), must stop the run early with a cost above it.
  const Scene scene = load_scene(std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml");
  const SimbodySimulator simulator(scene);
  const Outcome rest = simulator.settle(perceived_configuration(scene));
  ASSERT_EQ(rest.status, OutcomeStatus::ok);
  Job job;
  job.configuration = rest.child;
  job.active = scene.object_index("middle");
  const Outcome full = simulator.simulate(job);

  std::atomic<int> reads{0};
  job.live_budget = [&reads] { return ++reads > 3 ? 1.05 : std::numeric_limits<double>::infinity(); };
  const Outcome stopped = simulator.simulate(job);
  EXPECT_EQ(stopped.status, OutcomeStatus::exceeds_budget) << stopped.message;
  EXPECT_GT(stopped.costs.weighted_swept_volume, 1.05);
  EXPECT_GT(reads.load(), 3);
  EXPECT_LT(stopped.stats.simulated_time, full.stats.simulated_time);
}

}  // namespace
}  // namespace sda
