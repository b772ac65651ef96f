#include "worker/simulation/object_boxes.h"

#include <algorithm>

#include "common/scene/shape.h"

namespace sda {

Eigen::AlignedBox3d object_box(const Scene& scene, int object, const Pose& pose) {
  Eigen::AlignedBox3d box;
  for (const auto& p : transformed(hull_points(scene.objects[object].shape), pose)) box.extend(p);
  return box;
}

std::vector<Eigen::AlignedBox3d> object_boxes(const Scene& scene, const Configuration& configuration) {
  std::vector<Eigen::AlignedBox3d> boxes;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i)
    boxes.push_back(object_box(scene, configuration.objects[i], configuration.poses[i]));
  return boxes;
}

int slot_of(const Configuration& configuration, int object) {
  const auto it = std::find(configuration.objects.begin(), configuration.objects.end(), object);
  return it == configuration.objects.end() ? -1 : static_cast<int>(it - configuration.objects.begin());
}

}  // namespace sda
