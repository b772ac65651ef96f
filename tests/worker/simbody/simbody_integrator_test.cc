// Tests the Simbody world's integrator choice (SimulationSettings::implicit_integrator, fixed_step):
// CPodes' implicit BDF by default, error-controlled semi-explicit Euler without it, or
// semi-explicit Euler at a fixed step. A box in free fall tells them apart: after n
// steps of h from rest, semi-explicit Euler (velocity first, then position with the new velocity) has fallen g h² n (n
// + 1) / 2, which is g h t / 2 more than the exact g t² / 2.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

constexpr double kG = 9.81;

// A box 1 m above the floor, falling for 0.1 s: it is 5 cm short of the floor by then.
double height_after_a_tenth(const SimulationSettings& settings, std::int64_t* steps) {
  const Scene scene = parse_scene(R"(name: fall
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-2, -2, -2], max: [2, 2, 2]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 1]}}
)",
                                  "fall.yaml", ".");
  const auto world =
      make_engine(EngineKind::simbody)->world(scene, perceived_configuration(scene), settings, nullptr, -1);
  world->step_to(0.1);
  *steps = world->steps();
  return world->object_poses()[0].position.z();
}

TEST(SimbodyIntegrator, ByDefaultItIsImplicitAndFallsWithinItsAccuracy) {
  // CPodes' BDF starts at order 1 and raises it; from order 2 on it is exact on a fall's
  // quadratic, so z ends within the accuracy (1e-3) of the 4.9 cm fallen, 0.05 mm, of the exact
  // 1 − g t² / 2 (measured 0.007 mm), where semi-explicit Euler is 0.61 mm low. It too keeps to
  // the 2.5 ms cap: at least 40 steps (measured 43).
  std::int64_t steps = 0;
  const double z = height_after_a_tenth({}, &steps);
  EXPECT_GE(steps, 40);
  EXPECT_NEAR(z, 1 - kG * 0.1 * 0.1 / 2, 1e-3 * kG * 0.1 * 0.1 / 2);
}

TEST(SimbodyIntegrator, TheExplicitOnesEachStepIsTwoHalfStepsOfSemiExplicitEulerAtUpToTheStepCap) {
  // Nothing in free fall limits the error control, so it steps at the 2.5 ms cap: 40 steps, each
  // judged against one full step and carried out as two of 1.25 ms, so z falls as 80 steps of
  // semi-explicit Euler do (below), 0.61 mm lower than the exact 1 − g t² / 2.
  SimulationSettings s;
  s.implicit_integrator = false;
  std::int64_t steps = 0;
  const double z = height_after_a_tenth(s, &steps);
  EXPECT_EQ(steps, 40);
  EXPECT_NEAR(z, 1 - kG * 1.25e-3 * 1.25e-3 * 80 * 81 / 2, 1e-9);
}

TEST(SimbodyIntegrator, AFixedStepTakesThatStepAndFallsAsSemiExplicitEulerDoes) {
  // 100 steps of 1 ms: 0.49 mm lower than the exact fall.
  SimulationSettings s;
  s.fixed_step = 1e-3;
  std::int64_t steps = 0;
  const double z = height_after_a_tenth(s, &steps);
  EXPECT_EQ(steps, 100);
  EXPECT_NEAR(z, 1 - kG * 1e-6 * 100 * 101 / 2, 1e-9);
}

}  // namespace
}  // namespace sda
