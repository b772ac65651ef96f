#include "coordinator/search/heuristic_orders.h"

#include <algorithm>
#include <numeric>

#include "common/scene/scene_checks.h"
#include "common/search/pose_sampling.h"
#include "common/search/seeded_random.h"

namespace sda {
namespace {

struct Reach {
  int object;
  double top;    // [m] highest hull point
  double front;  // [m] furthest hull point along the access direction
};

std::vector<Reach> reaches(const Scene& scene, const Configuration& c) {
  std::vector<Reach> out;
  for (std::size_t i = 0; i < c.objects.size(); ++i) {
    SceneObject o = scene.objects[c.objects[i]];
    o.pose = c.poses[i];
    Reach r{c.objects[i], -1e9, -1e9};
    for (const auto& p : world_hull_points(o)) {
      r.top = std::max(r.top, p.z());
      r.front = std::max(r.front, p.dot(scene.access.direction));
    }
    out.push_back(r);
  }
  return out;
}

bool higher(const Reach& a, const Reach& b) { return a.top > b.top || (a.top == b.top && a.object < b.object); }

}  // namespace

std::vector<int> top_first_order(const Scene& scene, const Configuration& perceived) {
  std::vector<Reach> r = reaches(scene, perceived);
  std::sort(r.begin(), r.end(), higher);
  std::vector<int> order;
  for (const auto& x : r) order.push_back(x.object);
  return order;
}

std::vector<int> front_first_order(const Scene& scene, const Configuration& perceived) {
  std::vector<Reach> left = reaches(scene, perceived);
  std::vector<int> order;
  while (!left.empty()) {
    const double frontmost = std::max_element(left.begin(), left.end(), [](const Reach& a, const Reach& b) {
                               return a.front < b.front;
                             })->front;
    const auto row_end =
        std::partition(left.begin(), left.end(), [&](const Reach& r) { return r.front >= frontmost - kFrontRow; });
    std::sort(left.begin(), row_end, higher);
    for (auto it = left.begin(); it != row_end; ++it) order.push_back(it->object);
    left.erase(left.begin(), row_end);
  }
  return order;
}

std::vector<int> random_order(const Configuration& perceived, std::uint64_t seed) {
  std::vector<int> order = perceived.objects;
  SeededRandom random(configuration_seed(seed, perceived));
  for (std::size_t i = order.size(); i > 1; --i)  // Fisher–Yates
    std::swap(order[i - 1], order[static_cast<std::size_t>(random.uniform() * i)]);
  return order;
}

}  // namespace sda
