#include "common/scene/scene.h"

namespace sda {

bool Workspace::contains(const Eigen::Vector3d& p, double tolerance) const {
  return (p.array() >= min.array() - tolerance).all() && (p.array() <= max.array() + tolerance).all();
}

int Scene::object_index(const std::string& object_name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == object_name) return static_cast<int>(i);
  return -1;
}

}  // namespace sda
