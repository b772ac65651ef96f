#include "worker/engines/physics_validation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {

namespace {

constexpr double kDeg = M_PI / 180;

Scene scene_text(const std::string& yaml) { return parse_scene(yaml, "physics-validation.yaml", "."); }

std::unique_ptr<PhysicsWorld> world_of(EngineKind engine, const Scene& scene, const SimulationSettings& settings) {
  return make_engine(engine)->world(scene, perceived_configuration(scene), settings, nullptr, -1);
}

// One object on a plane through the origin tilted `slope` about y (down towards +x), resting
// on it: its base centre at the origin. `shape` is the YAML of its shape.
Scene on_incline(double slope, const std::string& shape, double half_height, double friction) {
  std::ostringstream y;
  y.precision(17);
  y << "name: incline\nenvironment:\n  - {name: incline, plane: {normal: [" << std::sin(slope) << ", 0, "
    << std::cos(slope) << "], offset: 0}, friction: " << friction
    << "}\nworkspace: {min: [-3, -3, -3], max: [3, 3, 3]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n"
    << "  - {name: object, " << shape << ", mass: 1, friction: " << friction << ", pose: {xyz: ["
    << half_height * std::sin(slope) << ", 0, " << half_height * std::cos(slope) << "], rpy_deg: [0, " << slope / kDeg
    << ", 0]}}\n";
  return scene_text(y.str());
}

// The smallest x in [lo, hi] for which `happens(x)` holds, to `resolution`. `happens` must be
// false at lo and true at hi: a model for which it is not has no threshold in the bracket.
double threshold(const char* what, double lo, double hi, double resolution,
                 const std::function<bool(double)>& happens) {
  if (happens(lo)) throw std::runtime_error(std::string(what) + ": already at " + std::to_string(lo));
  if (!happens(hi)) throw std::runtime_error(std::string(what) + ": not even at " + std::to_string(hi));
  while (hi - lo > resolution) {
    const double mid = (lo + hi) / 2;
    (happens(mid) ? hi : lo) = mid;
  }
  return (lo + hi) / 2;
}

// The largest angle the first object's z axis turns from where it starts, over `seconds`
// sampled every 10 ms: how far it tipped, whatever it then does (a fallen can tumbles on).
double max_tilt(EngineKind engine, const Scene& scene, const SimulationSettings& settings, double seconds) {
  const auto world = world_of(engine, scene, settings);
  const Eigen::Vector3d start = scene.objects[0].pose.orientation * Eigen::Vector3d::UnitZ();
  double most = 0;
  for (int k = 1; k * 0.01 <= seconds + 1e-9; ++k) {
    world->step_to(k * 0.01);
    const Eigen::Vector3d now = world->object_poses()[0].orientation * Eigen::Vector3d::UnitZ();
    most = std::max(most, std::acos(std::clamp(start.dot(now), -1.0, 1.0)));
  }
  return most;
}

double tipping_angle(EngineKind engine, const SimulationSettings& settings, const std::string& shape,
                     double half_height) {
  return threshold("tipping", 5 * kDeg, 50 * kDeg, 0.1 * kDeg, [&](double slope) {
    return max_tilt(engine, on_incline(slope, shape, half_height, 1.5), settings, 2.0) > 30 * kDeg;
  });
}

}  // namespace

double sliding_onset(EngineKind engine, const SimulationSettings& settings) {
  return threshold("sliding", 20 * kDeg, 40 * kDeg, 0.1 * kDeg, [&](double slope) {
    const Scene scene = on_incline(slope, "box: {size: [0.2, 0.2, 0.1]}", 0.05, 0.6);
    const auto world = world_of(engine, scene, settings);
    world->step_to(1.0);
    return (world->object_poses()[0].position - scene.objects[0].pose.position).norm() > 0.05;
  });
}

double box_tipping_angle(EngineKind engine, const SimulationSettings& settings) {
  return tipping_angle(engine, settings, "box: {size: [0.1, 0.1, 0.3]}", 0.15);
}

double can_tipping_angle(EngineKind engine, const SimulationSettings& settings) {
  return tipping_angle(engine, settings, "cylinder: {radius: 0.04, length: 0.12}", 0.06);
}

double overhang_at_toppling(EngineKind engine, const SimulationSettings& settings) {
  return threshold("toppling", 0.3, 0.7, 0.005, [&](double f) {
    std::ostringstream y;
    y.precision(17);
    y << "name: edge\nenvironment:\n  - {name: board, box: {size: [0.5, 1.0, 0.04]}, pose: {xyz: [0.45, 0, 0.98]}}\n"
         "workspace: {min: [-3, -3, -3], max: [3, 3, 3]}\naccess: {direction: [-1, 0, 0]}\nobjects:\n"
         "  - {name: box, box: {size: [0.3, 0.2, 0.1]}, mass: 1, pose: {xyz: ["
      << 0.2 + 0.15 - 0.3 * f << ", 0, 1.05]}}\n";
    return max_tilt(engine, scene_text(y.str()), settings, 2.0) > 10 * kDeg;
  });
}

double landing_time(EngineKind engine, const SimulationSettings& settings) {
  const Scene scene = scene_text(R"(name: drop
environment:
  - {name: floor, plane: {normal: [0, 0, 1], offset: 0}}
workspace: {min: [-3, -3, -3], max: [3, 3, 3]}
access: {direction: [-1, 0, 0]}
objects:
  - {name: box, box: {size: [0.2, 0.2, 0.2]}, mass: 1, pose: {xyz: [0, 0, 0.6]}}
)");
  const auto world = world_of(engine, scene, settings);
  for (int k = 1; k <= 400; ++k) {
    world->step_to(k * 0.0025);
    if (world->object_poses()[0].position.z() - 0.1 < 1e-3) return k * 0.0025;
  }
  throw std::runtime_error("landing: the box had not landed after 1 s");
}

StackSlip stack_slip_on_incline(EngineKind engine, const SimulationSettings& settings) {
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
  const auto world = world_of(engine, scene, settings);
  world->step_to(2.0);
  const std::vector<Pose> end = world->object_poses();
  const auto moved = [&](int i) { return end[i].position - scene.objects[i].pose.position; };
  return {(moved(1) - moved(0)).norm(), (moved(2) - moved(1)).norm(), moved(0).norm()};
}

}  // namespace sda
