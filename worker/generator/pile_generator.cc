#include "worker/generator/pile_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/scene/scene_checks.h"
#include "common/search/perceived_configuration.h"
#include "worker/engines/engines.h"

namespace sda {
namespace {

// Where objects are dropped: a box of the template, and the level below and above it.
struct DropLevel {
  Eigen::Vector2d min, max;  // x, y of the region every hull point stays in
  double floor = 0;          // [m] the surface it rests on
  double ceiling = 10;       // [m] nothing may start above this
};

std::vector<DropLevel> drop_levels(PileKind kind) {
  if (kind == PileKind::container) return {{{0.45, -0.68}, {1.19, 0.68}, 0, 1.9}};
  // Two boards, 0.40 m apart: products stand at the front and back of each.
  return {{{0.25, -0.58}, {0.69, 0.58}, 1.0, 1.35}, {{0.25, -0.58}, {0.69, 0.58}, 1.4, 1.75}};
}

constexpr double kDropGap = 0.01;        // [m] an object starts this far above what it falls on
constexpr int kPlacementTries = 40;      // poses drawn for one object before its level counts as full
constexpr int kRedrawsPerObject = 20;    // drops of one object that may fail before the pile is given up
constexpr double kTiltedAngle = 10;      // [deg] off resting on a face: leaning
constexpr double kTippedAngle = 30;      // [deg] its own z (a product's height) off the vertical
constexpr double kStackedHeight = 0.01;  // [m]

struct Extent {
  Eigen::Vector3d min, max;  // of the hull points about the object's centre, in world axes
};

Extent extent(const SceneObject& object, const Eigen::Quaterniond& q) {
  Extent e{Eigen::Vector3d::Constant(1e9), Eigen::Vector3d::Constant(-1e9)};
  for (const auto& p : hull_points(object.shape)) {
    const Eigen::Vector3d w = q * p;
    e.min = e.min.cwiseMin(w);
    e.max = e.max.cwiseMax(w);
  }
  return e;
}

// A uniformly random rotation (Shoemake's method).
Eigen::Quaterniond random_rotation(SeededRandom& random) {
  const double u1 = random.uniform(), u2 = 2 * M_PI * random.uniform(), u3 = 2 * M_PI * random.uniform();
  return Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                            std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
}

// How an object is let go: cartons and boxes thrown in any way, cans mostly upright. The physics
// decides how each comes to rest: flat, on an edge against another, or on top of it.
Eigen::Quaterniond drop_orientation(const SceneObject& object, SeededRandom& random) {
  const double yaw = 2 * M_PI * random.uniform();
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  if (std::holds_alternative<CylinderShape>(object.shape)) {
    if (random.uniform() < 0.3)  // lying on its side
      return turn * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    const double tilt = deg_to_rad(15) * random.uniform();
    return turn * Eigen::Quaterniond(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
  }
  // Half of them stacked as packed, half tumbled.
  return random.uniform() < 0.5 ? random_rotation(random) : turn;
}

double top_under(const Scene& scene, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const DropLevel& level) {
  double top = level.floor;
  for (const auto& o : scene.objects) {
    Eigen::Vector3d a = Eigen::Vector3d::Constant(1e9), b = Eigen::Vector3d::Constant(-1e9);
    for (const auto& p : world_hull_points(o)) {
      a = a.cwiseMin(p);
      b = b.cwiseMax(p);
    }
    const bool over = a.x() < hi.x() && b.x() > lo.x() && a.y() < hi.y() && b.y() > lo.y();
    if (over && a.z() < level.ceiling && b.z() > level.floor - 0.01) top = std::max(top, b.z());
  }
  return top;
}

// A starting pose above the pile, clear of everything; false when the level has no room.
bool place(const Scene& scene, SceneObject& object, const std::vector<DropLevel>& levels, SeededRandom& random) {
  for (int tries = 0; tries < kPlacementTries; ++tries) {
    const DropLevel& level =
        levels[std::min(levels.size() - 1, static_cast<std::size_t>(random.uniform() * levels.size()))];
    const Eigen::Quaterniond q = drop_orientation(object, random);
    const Extent e = extent(object, q);
    const Eigen::Vector2d lo_c = level.min - e.min.head<2>(), hi_c = level.max - e.max.head<2>();
    if ((hi_c - lo_c).minCoeff() < 0) continue;
    const Eigen::Vector2d c(lo_c.x() + (hi_c.x() - lo_c.x()) * random.uniform(),
                            lo_c.y() + (hi_c.y() - lo_c.y()) * random.uniform());
    const double support = top_under(scene, c + e.min.head<2>(), c + e.max.head<2>(), level);
    const double z = support + kDropGap - e.min.z();
    if (z + e.max.z() > level.ceiling) continue;
    object.pose.position = Eigen::Vector3d(c.x(), c.y(), z);
    object.pose.orientation = q;
    return true;
  }
  return false;
}

std::string object_name(Product product, int index) {
  return std::string(to_string(product)) + std::to_string(index + 1);
}

std::string describe_request(const PileRequest& r) {
  std::string mix;
  for (Product p : r.mix) mix += (mix.empty() ? "" : ",") + std::string(to_string(p));
  return "Generated by sda scene generate --kind " + std::string(to_string(r.kind)) + " --objects " +
         std::to_string(r.objects) + " --mix " + mix + " --seed " + std::to_string(r.seed) + " --engine " +
         std::string(to_string(r.engine)) + ": objects dropped one at a time at random poses, each drop settled.";
}

}  // namespace

std::string_view to_string(PileKind kind) { return kind == PileKind::container ? "container" : "shelf"; }

Scene pile_template(PileKind kind) {
  Scene s;
  if (kind == PileKind::container) {
    // A 20-ft container's rear section, open to -x: floor, back wall and side walls as planes.
    s.environment = {
        {"floor", PlaneShape{Eigen::Vector3d::UnitZ(), 0}, {}, kDefaultFriction},
        {"back_wall", PlaneShape{-Eigen::Vector3d::UnitX(), -1.2}, {}, kDefaultFriction},
        {"left_wall", PlaneShape{Eigen::Vector3d::UnitY(), -0.7}, {}, kDefaultFriction},
        {"right_wall", PlaneShape{-Eigen::Vector3d::UnitY(), -0.7}, {}, kDefaultFriction},
    };
    s.workspace = {Eigen::Vector3d(-0.6, -0.7, -0.02), Eigen::Vector3d(1.25, 0.7, 2.0)};
  } else {
    // A gondola shelf open to -x: two boards 0.5 m deep with a back panel and a board above; the
    // floor is below the workspace, so what falls off the lower board is lost.
    const auto board = [](const std::string& name, double z) {
      EnvironmentPart p{name, BoxShape{Eigen::Vector3d(0.5, 1.2, 0.04)}, {}, 0.5};
      p.pose.position = Eigen::Vector3d(0.45, 0, z);
      return p;
    };
    s.environment = {board("lower_board", 0.98), board("upper_board", 1.38), board("top_board", 1.78)};
    EnvironmentPart back{"back_panel", BoxShape{Eigen::Vector3d(0.04, 1.2, 0.8)}, {}, 0.5};
    back.pose.position = Eigen::Vector3d(0.72, 0, 1.38);
    s.environment.push_back(back);
    s.workspace = {Eigen::Vector3d(-0.6, -0.6, 0.9), Eigen::Vector3d(0.75, 0.6, 1.76)};
    s.drops.floor = 0;  // what falls off lands on the shop's floor
  }
  s.access.direction = -Eigen::Vector3d::UnitX();
  return s;
}

GeneratedPile generate_pile(const PileRequest& request, const std::function<void(int)>& placed) {
  if (request.objects < 1 || request.objects > 40)
    throw std::invalid_argument("--objects must be in 1..40, not " + std::to_string(request.objects));
  PileRequest r = request;
  if (r.mix.empty())
    r.mix = r.kind == PileKind::container ? std::vector<Product>{Product::carton}
                                          : std::vector<Product>{Product::can, Product::box};
  GeneratedPile out;
  Scene& scene = out.scene;
  scene = pile_template(r.kind);
  scene.name = std::string(to_string(r.kind)) + "-" + std::to_string(r.objects) + "-seed" + std::to_string(r.seed);
  scene.description = describe_request(r);
  scene.settled_with = std::string(to_string(r.engine));
  scene.settled_settings = changed_settings(r.settings);
  const std::vector<DropLevel> levels = drop_levels(r.kind);
  SeededRandom random(mix_seed(r.seed, static_cast<std::uint64_t>(r.kind) * 1000 + r.objects));

  // A drop may bounce far and take long to calm down; only the final pile must rest as usual.
  SimulationSettings drop = r.settings;
  drop.unstable_distance = 100;
  drop.max_settle_time = 6;
  for (int i = 0; i < r.objects; ++i) {
    const Product product =
        r.mix[std::min(r.mix.size() - 1, static_cast<std::size_t>(random.uniform() * r.mix.size()))];
    SceneObject object = draw_product(product, random, object_name(product, i));
    bool rested = false;
    std::string why;
    for (int attempt = 0; attempt < kRedrawsPerObject && !rested; ++attempt) {
      if (!place(scene, object, levels, random))
        throw std::runtime_error("no room for object " + std::to_string(i + 1) + " of " + std::to_string(r.objects) +
                                 " (" + std::string(to_string(product)) + ") in the " + std::string(to_string(r.kind)) +
                                 ": ask for fewer objects");
      scene.objects.push_back(object);
      const auto simulator = make_simulator(r.engine, scene, drop);
      const Outcome settled = simulator->settle(perceived_configuration(scene));
      if (settled.status == OutcomeStatus::ok) {
        for (std::size_t k = 0; k < scene.objects.size(); ++k) scene.objects[k].pose = settled.child.poses[k];
        rested = true;
      } else {
        scene.objects.pop_back();
        ++out.shape.redrawn;
        why = settled.message;
      }
    }
    if (!rested)
      throw std::runtime_error("object " + std::to_string(i + 1) + " never came to rest in " +
                               std::to_string(kRedrawsPerObject) + " drops (the last: " + why + ")");
    if (placed) placed(i + 1);
  }
  // The pile as written must rest under the usual settings, as every scene a plan starts from.
  const auto simulator = make_simulator(r.engine, scene, r.settings);
  const Outcome final_settle = simulator->settle(perceived_configuration(scene));
  if (final_settle.status != OutcomeStatus::ok)
    throw std::runtime_error("the generated pile does not rest: " + final_settle.message);
  for (std::size_t k = 0; k < scene.objects.size(); ++k) scene.objects[k].pose = final_settle.child.poses[k];
  const int redrawn = out.shape.redrawn;
  out.shape = pile_shape(scene, r.kind);
  out.shape.redrawn = redrawn;
  return out;
}

PileShape pile_shape(const Scene& scene, PileKind kind) {
  PileShape shape;
  const std::vector<DropLevel> levels = drop_levels(kind);
  for (const auto& o : scene.objects) {
    // Tilt: the least angle between world z and a face normal; a can rests on an end (axis
    // vertical) or on its side (axis horizontal).
    const Eigen::Matrix3d R = o.pose.orientation.toRotationMatrix();
    const auto off_vertical = [&](int axis) { return rad_to_deg(std::acos(std::min(1.0, std::abs(R(2, axis))))); };
    double least = 180;
    if (std::holds_alternative<CylinderShape>(o.shape))
      least = std::min(off_vertical(2), std::abs(90 - off_vertical(2)));
    else
      for (int axis = 0; axis < 3; ++axis) least = std::min(least, off_vertical(axis));
    if (least > kTiltedAngle) ++shape.leaning;
    if (off_vertical(2) > kTippedAngle) ++shape.tipped;
    double lowest = 1e9;
    for (const auto& p : world_hull_points(o)) lowest = std::min(lowest, p.z());
    double surface = -1e9;  // the highest floor or board at or below the object
    for (const auto& level : levels)
      if (level.floor <= lowest + 0.005) surface = std::max(surface, level.floor);
    if (lowest - surface > kStackedHeight) ++shape.stacked;
  }
  return shape;
}

}  // namespace sda
