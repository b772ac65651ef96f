#include "common/scene/depenetration.h"

#include <algorithm>

namespace sda {

Depenetrator::Depenetrator(const Scene& scene) : environment_(scene.environment) {
  for (const SceneObject& o : scene.objects) hulls_.push_back(convex_polytope(hull_points(o.shape)));
}

Depenetration Depenetrator::operator()(const std::vector<int>& objects, std::vector<Pose> poses, double kept,
                                       int max_rounds) const {
  std::vector<ConvexPolytope> hulls;
  for (std::size_t i = 0; i < objects.size(); ++i)
    hulls.push_back(placed(hulls_.at(static_cast<std::size_t>(objects[i])), poses[i]));

  // Pushed to half of kept: pushed to kept itself, a stack on a floor approaches it only in the
  // limit (each pair parted pushes the lower one back into what is below).
  const double target = 0.5 * kept;
  Depenetration out;
  auto move = [&](std::size_t i, const Eigen::Vector3d& t) {
    translate(hulls[i], t);
    poses[i].position += t;
  };
  for (int round = 0; round <= max_rounds; ++round) {
    // The deepest overlap this pass met, before its pushes: the pass that meets none past
    // `kept` has moved nothing, and ends the loop.
    double deepest = 0;
    for (std::size_t i = 0; i < hulls.size(); ++i) {
      for (std::size_t j = i + 1; j < hulls.size(); ++j) {
        if (!hulls[i].bounds.intersects(hulls[j].bounds)) continue;
        const Penetration p = penetration(hulls[i], hulls[j]);
        deepest = std::max(deepest, p.depth);
        if (p.depth <= kept || round == max_rounds) continue;
        const Eigen::Vector3d half = 0.5 * (p.depth - target) * p.axis;
        move(i, -half);
        move(j, half);
      }
      const double into_environment = environment_.deepest(hulls[i]).depth;
      deepest = std::max(deepest, into_environment);
      if (round < max_rounds && into_environment > kept) move(i, environment_.push_out(hulls[i], target));
    }
    if (round == 0) out.deepest_before = deepest;
    out.deepest_after = deepest;
    out.rounds = round;
    if (deepest <= kept) break;
  }
  out.poses = std::move(poses);
  return out;
}

}  // namespace sda
