#include "common/scene/drop_cost.h"

#include <algorithm>

namespace sda {

double resting_height(const Shape& shape) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : hull_points(shape)) half = half.cwiseMax(p.cwiseAbs());
  return half.minCoeff();
}

double fall_height(const Scene& scene, double resting_height, double z) {
  const double floor = scene.drops.floor.value_or(scene.workspace.min.z());
  return std::max(0.0, z - floor - resting_height);
}

double drop_cost(const Scene& scene, int object, double height) {
  const SceneObject& o = scene.objects.at(static_cast<std::size_t>(object));
  const double energy = o.mass * kGravity * height;  // [J] released by the fall
  return o.fragility * (std::max(1.0, scene.planner.threshold) + energy / scene.drops.reference_energy);
}

}  // namespace sda
