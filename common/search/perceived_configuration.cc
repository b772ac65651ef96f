#include "common/search/perceived_configuration.h"

namespace sda {

Configuration perceived_configuration(const Scene& scene) {
  Configuration c;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    c.objects.push_back(static_cast<int>(i));
    c.poses.push_back(scene.objects[i].pose);
  }
  return c;
}

}  // namespace sda
