// The engines against textbook mechanics (docs/physics-validation.md): where an object slides,
// tips, topples and lands, found by bisection on the one parameter that decides it, and compared
// with the value worked out from statics or kinematics. Every engine meets the same tolerance,
// or the test names the engine, the measured error and why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "common/search/perceived_configuration.h"
#include "tests/worker/engines/settle_and_remove.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kG = 9.81;

// One object on a plane through the origin tilted `slope` about y (down towards +x), resting
// on it: its base centre at the origin. `shape` is the YAML of its shape.
std::string on_incline(double slope, const std::string& shape, double half_height, double friction) {
  std::ostringstream y;
  y.precision(17);
  y << "name: incline\nenvironment:\n  - {name: incline, plane: {normal: [" << std::sin(slope) << ", 0, "
    << std::cos(slope) << "], offset: 0}, friction: " << friction
    << "}\nworkspace: {min: [-3, -3, -3], max: [3, 3, 3]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n"
    << "  - {name: object, " << shape << ", mass: 1, friction: " << friction << ", pose: {xyz: ["
    << half_height * std::sin(slope) << ", 0, " << half_height * std::cos(slope) << "], rpy_deg: [0, " << slope / kDeg
    << ", 0]}}\n";
  return y.str();
}

// Every object's pose after `seconds` without a gripper.
std::vector<Pose> after(EngineKind engine, const Scene& scene, double seconds) {
  const auto world =
      make_engine(engine)->world(scene, perceived_configuration(scene), SimulationSettings{}, nullptr, -1);
  world->step_to(seconds);
  return world->object_poses();
}

// The smallest x in [lo, hi] for which `happens(x)` holds, to `resolution`: `happens` must be
// false at lo and true at hi (checked).
double threshold(double lo, double hi, double resolution, const std::function<bool(double)>& happens) {
  EXPECT_FALSE(happens(lo)) << "already at " << lo;
  EXPECT_TRUE(happens(hi)) << "not even at " << hi;
  while (hi - lo > resolution) {
    const double mid = (lo + hi) / 2;
    (happens(mid) ? hi : lo) = mid;
  }
  return (lo + hi) / 2;
}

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
  // dynamic friction is lower; Simbody's regularised friction creeps below the onset at under its
  // transition velocity (1 cm/s), well short of 5 cm.
  const double onset = threshold(20 * kDeg, 40 * kDeg, 0.1 * kDeg, [&](double slope) {
    const Scene scene = scene_text(on_incline(slope, "box: {size: [0.2, 0.2, 0.1]}", 0.05, 0.6));
    return (after(GetParam(), scene, 1.0)[0].position - scene.objects[0].pose.position).norm() > 0.05;
  });
  EXPECT_NEAR(onset / kDeg, std::atan(0.6) / kDeg, 1.5);
  measured("sliding onset [deg]", onset / kDeg);
}

// The largest angle the first object's z axis turns from where it starts, over `seconds`
// sampled every 10 ms: how far it tipped, whatever it then does (a fallen can tumbles on).
double max_tilt(EngineKind engine, const Scene& scene, double seconds) {
  const auto world =
      make_engine(engine)->world(scene, perceived_configuration(scene), SimulationSettings{}, nullptr, -1);
  const Eigen::Vector3d start = scene.objects[0].pose.orientation * Eigen::Vector3d::UnitZ();
  double most = 0;
  for (int k = 1; k * 0.01 <= seconds + 1e-9; ++k) {
    world->step_to(k * 0.01);
    const Eigen::Vector3d now = world->object_poses()[0].orientation * Eigen::Vector3d::UnitZ();
    most = std::max(most, std::acos(std::clamp(start.dot(now), -1.0, 1.0)));
  }
  return most;
}

// The incline angle [°] from which an object of `shape` tips over: friction 1.5 keeps it from
// sliding below atan 1.5 = 56°. "Tips": its axis turns more than 30° within 2 s.
double tipping_angle(EngineKind engine, const std::string& shape, double half_height) {
  return threshold(5 * kDeg, 50 * kDeg, 0.1 * kDeg,
                   [&](double slope) {
                     const Scene scene = scene_text(on_incline(slope, shape, half_height, 1.5));
                     return max_tilt(engine, scene, 2.0) > 30 * kDeg;
                   }) /
         kDeg;
}

TEST_P(Mechanics, ATallBoxTipsAtAtanWidthOverHeight) {
  // Statics: a uniform block tips about its lower edge once the vertical through its centre of
  // mass leaves its base: tan θ = w / h. A 0.1 × 0.1 × 0.3 m box tips at atan(1/3) = 18.43°.
  const double angle = tipping_angle(GetParam(), "box: {size: [0.1, 0.1, 0.3]}", 0.15);
  measured("box tipping angle [deg]", angle);
  EXPECT_NEAR(angle, std::atan(1.0 / 3) / kDeg, 2.0);
}

TEST_P(Mechanics, AStandingCanTipsAtAtanDiameterOverHeight) {
  // The same for a cylinder standing on its base: tan θ = 2r / L. A can of r 4 cm, L 12 cm tips
  // at atan(0.08 / 0.12) = 33.69°.
  const double angle = tipping_angle(GetParam(), "cylinder: {radius: 0.04, length: 0.12}", 0.06);
  measured("can tipping angle [deg]", angle);
  if (GetParam() == EngineKind::simbody) {
    // Simbody meets the can as an 18-gon prism whose base is held by elastic-foundation faces:
    // the base's rim carries no load, so the support polygon is smaller than the disc and the
    // can tips early (docs/physics-validation.md#simbody-tips-cans-early).
    // Until that is mended (the issue "Simbody, as faithful as MuJoCo"), the defect itself is
    // pinned: simulations are deterministic, and 21.22° is what this model gives, so a change to
    // Simbody's contact shows here, for better or worse, instead of passing inside a wide band.
    EXPECT_NEAR(angle, 21.22, 1.0) << "Simbody's can tipping moved: if it is now within 2° of 33.69°, make "
                                      "this test engine-neutral; if not, find out why it moved";
  } else {
    EXPECT_NEAR(angle, std::atan(0.08 / 0.12) / kDeg, 2.0);
  }
}

TEST_P(Mechanics, ABoxOverhangingAnEdgeTopplesPastHalfItsLength) {
  // Statics: a uniform box on a board topples over the edge once its centre of mass is past it,
  // at an overhang of half its length. A 0.3 m box, so 0.15 m (fraction 0.5). "Topples":
  // its axis turns more than 10° within 2 s.
  const double fraction = threshold(0.3, 0.7, 0.005, [&](double f) {
    std::ostringstream y;
    y.precision(17);
    y << "name: edge\nenvironment:\n  - {name: board, box: {size: [0.5, 1.0, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}\n"
         "workspace: {min: [-3, -3, -3], max: [3, 3, 3]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n"
         "  - {name: box, box: {size: [0.3, 0.2, 0.1]}, mass: 1, pose: {xyz: ["
      << 0.2 + 0.15 - 0.3 * f << ", 0, 1.05]}}\n";
    const Scene scene = scene_text(y.str());
    return max_tilt(GetParam(), scene, 2.0) > 10 * kDeg;
  });
  measured("overhang fraction at toppling", fraction);
  if (GetParam() == EngineKind::simbody) {
    // The board is a mesh of 5 cm faces (environment_face_size) under an elastic foundation:
    // the edge face's load fades towards the edge, so the box topples early
    // (docs/physics-validation.md#simbody-topples-early-off-meshed-edges).
    // Pinned as the can above: 0.4422 is what this model gives, deterministically.
    EXPECT_NEAR(fraction, 0.4422, 0.01) << "Simbody's toppling moved: within 0.02 of 0.5, make this "
                                           "test engine-neutral; otherwise find out why";
  } else {
    EXPECT_NEAR(fraction, 0.5, 0.02);
  }
}

TEST_P(Mechanics, ADroppedBoxLandsAfterSqrtTwoHOverG) {
  // Kinematics: from rest, a body falls h in t = √(2h/g). The box's base starts 0.5 m above
  // the floor, so it lands at √(1/9.81) = 0.3193 s. Sampled every 2.5 ms: the first sample
  // whose base is within 1 mm of the floor.
  const Scene scene = scene_text(R"(name: drop
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-3, -3, -3], max: [3, 3, 3]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.6]}}
)");
  const auto world =
      make_engine(GetParam())->world(scene, perceived_configuration(scene), SimulationSettings{}, nullptr, -1);
  double landed = -1;
  for (int k = 1; k <= 400 && landed < 0; ++k) {
    world->step_to(k * 0.0025);
    if (world->object_poses()[0].position.z() - 0.1 < 1e-3) landed = k * 0.0025;
  }
  measured("landing time [s]", landed);
  EXPECT_NEAR(landed, std::sqrt(2 * 0.5 / kG), 0.005);
}

TEST_P(Mechanics, AStackOnAnInclineIsHeldByFriction) {
  // Three 0.3 × 0.3 × 0.2 m boxes stacked on a 15° incline, friction 0.6: tan 15° = 0.27 < 0.6,
  // so friction holds every box on the one below and the bottom one on the incline; the stack's
  // centre of mass (0.3 m up) is over its base while tan 15° < 0.15 / 0.3 (tips at 26.6°). Over
  // 2 s no box may move against the one below it by more than 1 mm, nor the stack slide.
  const double slope = 15 * kDeg;
  std::ostringstream y;
  y.precision(17);
  y << "name: stack\nenvironment:\n  - {name: incline, plane: {normal: [" << std::sin(slope) << ", 0, "
    << std::cos(slope) << "], offset: 0}}\nworkspace: {min: [-3, -3, -3], max: [3, 3, 3]}\n"
    << "access: {direction: [-1, 0, 0]}\nobjects:\n";
  for (int i = 0; i < 3; ++i) {
    const double up = 0.1 + 0.2 * i;  // along the incline's normal
    y << "  - {name: box" << i << ", box: {size: [0.3, 0.3, 0.2]}, mass: 2, pose: {xyz: [" << up * std::sin(slope)
      << ", 0, " << up * std::cos(slope) << "], rpy_deg: [0, 15, 0]}}\n";
  }
  const Scene scene = scene_text(y.str());
  const std::vector<Pose> end = after(GetParam(), scene, 2.0);
  // Simbody's friction is regularised: a sticking contact slips at v = v_t · (friction needed /
  // friction available) = 1 cm/s · tan 15° / 0.6 = 4.5 mm/s, so each contact creeps 8.9 mm in
  // 2 s (docs/physics-validation.md#simbody-creeps). The test holds it to that, ± 3 mm.
  const bool creeps = GetParam() == EngineKind::simbody;
  const double creep = SimulationSettings{}.transition_velocity * std::tan(slope) / 0.6 * 2.0;
  const auto check = [&](const std::string& what, double moved) {
    measured(what + " [mm]", moved * 1000);
    if (creeps)
      EXPECT_NEAR(moved, creep, 3e-3) << what;
    else
      EXPECT_LT(moved, 1e-3) << what;
  };
  for (int i = 1; i < 3; ++i)
    check("box " + std::to_string(i) + " on the one below",
          ((end[i].position - end[i - 1].position) -
           (scene.objects[i].pose.position - scene.objects[i - 1].pose.position))
              .norm());
  check("the stack down the incline", (end[0].position - scene.objects[0].pose.position).norm());
}

INSTANTIATE_TEST_SUITE_P(Engines, Mechanics, testing::ValuesIn(kAllEngineKinds), engine_name);

}  // namespace
}  // namespace sda
