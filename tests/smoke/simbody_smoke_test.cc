// Smoke test: Simbody builds a system and integrates it (a free body falling under gravity).
#include <gtest/gtest.h>

#include "Simbody.h"

namespace {

TEST(SimbodySmoke, FreeBodyFallsAsGravityPredicts) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::UniformGravity gravity(forces, matter, Vec3(0, 0, -9.81));
  Body::Rigid body(MassProperties(2.0, Vec3(0), UnitInertia::brick(0.1, 0.1, 0.1)));
  MobilizedBody::Free box(matter.Ground(), Transform(Vec3(0, 0, 1.0)), body, Transform());
  State state = system.realizeTopology();
  system.realizeModel(state);

  RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-8);
  TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(0.5);

  // z(t) = z0 − g t² / 2 = 1 − 9.81 · 0.25 / 2 = −0.22625 m; no other force acts.
  const Vec3 position = box.getBodyOriginLocation(integrator.getState());
  EXPECT_NEAR(position[2], 1.0 - 9.81 * 0.25 / 2, 1e-6);
  EXPECT_NEAR(position[0], 0.0, 1e-12);
}

}  // namespace
