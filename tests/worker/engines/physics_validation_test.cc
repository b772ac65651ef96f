// Tests worker/engines/physics_validation.h: the engines against textbook mechanics
// (docs/physics-validation.md). Each case's threshold, found by bisection on the one parameter
// that decides it, is compared with the value worked out from statics or kinematics. Every
// engine meets the same tolerance, or the test names the engine, the measured error and why.
#include "worker/engines/physics_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/worker/engines/settle_and_remove.h"

namespace sda {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kG = 9.81;

class Mechanics : public testing::TestWithParam<EngineKind> {};

// The measured value, in the test's output and its XML record (docs/physics-validation.md quotes them).
void measured(const std::string& what, double value) {
  std::printf("[ measured ] %s: %.4g\n", what.c_str(), value);
  testing::Test::RecordProperty(what, std::to_string(value));
}

TEST_P(Mechanics, ABoxSlidesDownAnInclineFromAtanMu) {
  // Statics: a block on an incline of angle θ holds while tan θ ≤ μ. With μ = 0.6 it slides
  // from atan 0.6 = 30.96°. The block is 0.2 × 0.2 × 0.1 m, so it would tip only at
  // atan(0.2 / 0.1) = 63°. "Slides": more than 5 cm down the slope in 1 s. Sliding at 1.5° past
  // the onset accelerates at g (sin θ − μ cos θ) ≥ 0.2 m/s² (10 cm in 1 s), faster where the
  // dynamic friction is lower.
  const double onset = sliding_onset(GetParam(), {});
  EXPECT_NEAR(onset / kDeg, std::atan(0.6) / kDeg, 1.5);
  measured("sliding onset [deg]", onset / kDeg);
}

TEST_P(Mechanics, ATallBoxTipsAtAtanWidthOverHeight) {
  // Statics: a uniform block tips about its lower edge once the vertical through its centre of
  // mass leaves its base: tan θ = w / h. A 0.1 × 0.1 × 0.3 m box tips at atan(1/3) = 18.43°.
  const double angle = box_tipping_angle(GetParam(), {}) / kDeg;
  measured("box tipping angle [deg]", angle);
  EXPECT_NEAR(angle, std::atan(1.0 / 3) / kDeg, 2.0);
}

TEST_P(Mechanics, AStandingCanTipsAtAtanDiameterOverHeight) {
  // The same for a cylinder standing on its base: tan θ = 2r / L. A can of r 4 cm, L 12 cm tips
  // at atan(0.08 / 0.12) = 33.69°.
  const double angle = can_tipping_angle(GetParam(), {}) / kDeg;
  measured("can tipping angle [deg]", angle);
  EXPECT_NEAR(angle, std::atan(0.08 / 0.12) / kDeg, 2.0);
}

TEST_P(Mechanics, ABoxOverhangingAnEdgeTopplesPastHalfItsLength) {
  // Statics: a uniform box on a board topples over the edge once its centre of mass is past it,
  // at an overhang of half its length. A 0.3 m box, so 0.15 m (fraction 0.5). "Topples":
  // its axis turns more than 10° within 2 s.
  const double fraction = overhang_at_toppling(GetParam(), {});
  measured("overhang fraction at toppling", fraction);
  EXPECT_NEAR(fraction, 0.5, 0.02);
}

TEST_P(Mechanics, ADroppedBoxLandsAfterSqrtTwoHOverG) {
  // Kinematics: from rest, a body falls h in t = √(2h/g). The box's base starts 0.5 m above
  // the floor, so it lands at √(1/9.81) = 0.3193 s, to within the 2.5 ms sampling.
  const double landed = landing_time(GetParam(), {});
  measured("landing time [s]", landed);
  EXPECT_NEAR(landed, std::sqrt(2 * 0.5 / kG), 0.005);
}

TEST_P(Mechanics, AStackOnAnInclineIsHeldByFriction) {
  // Three 0.3 × 0.3 × 0.2 m boxes stacked on a 15° incline, friction 0.6: tan 15° = 0.27 < 0.6,
  // so friction holds every box on the one below and the bottom one on the incline; the stack's
  // centre of mass (0.3 m up) is over its base while tan 15° < 0.15 / 0.3 (tips at 26.6°). Over
  // 2 s no box may move against the one below it by more than 1 mm, nor the stack slide.
  const StackSlip slip = stack_slip_on_incline(GetParam(), {});
  const auto check = [&](const std::string& what, double moved) {
    measured(what + " [mm]", moved * 1000);
    EXPECT_LT(moved, 1e-3) << what;
  };
  check("box 1 on the one below", slip.middle_on_bottom);
  check("box 2 on the one below", slip.top_on_middle);
  check("the stack down the incline", slip.bottom);
}

INSTANTIATE_TEST_SUITE_P(Engines, Mechanics, testing::ValuesIn(kAllEngineKinds), engine_name);

// Simbody's own contact (elastic foundations on meshes, regularised friction), the default
// before point contact and what the paper's experiment was measured with, misses three aims,
// each for a reason of the model (docs/physics-validation.md#simbodys-own-contact). The defects
// are pinned, deterministic as they are, so that the setting that keeps the old model
// (point_contact=0, implicit_integrator=0) goes on giving what it gave.
TEST(SimbodysOwnContact, TipsCansEarlyTopplesEarlyAndCreepsAsMeasured) {
  SimulationSettings own;
  own.point_contact = false;
  own.implicit_integrator = false;
  // The can is an 18-gon prism on soft rim faces, released with an undamped rocking: 21.22°.
  EXPECT_NEAR(can_tipping_angle(EngineKind::simbody, own) / kDeg, 21.22, 1.0);
  // The board's 5 cm edge face is loaded at its centre, 2.5 cm in: the box topples at 0.4422.
  EXPECT_NEAR(overhang_at_toppling(EngineKind::simbody, own), 0.4422, 0.01);
  // A sticking contact slips at v = v_t · (friction needed / available) = 1 cm/s · tan 15° / 0.6
  // = 4.5 mm/s: 8.9 mm in 2 s at each contact of the stack, ± 3 mm.
  const double creep = own.transition_velocity * std::tan(15 * kDeg) / 0.6 * 2.0;
  const StackSlip slip = stack_slip_on_incline(EngineKind::simbody, own);
  EXPECT_NEAR(slip.middle_on_bottom, creep, 3e-3);
  EXPECT_NEAR(slip.top_on_middle, creep, 3e-3);
  EXPECT_NEAR(slip.bottom, creep, 3e-3);
}

}  // namespace
}  // namespace sda
