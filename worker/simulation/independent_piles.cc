#include "worker/simulation/independent_piles.h"

#include <algorithm>
#include <numeric>

#include "worker/simulation/object_boxes.h"

namespace sda {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::vector<std::vector<int>> independent_piles(const Scene& scene, const Configuration& root,
                                                const SimulationSettings& settings, double margin) {
  const int n = static_cast<int>(root.objects.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int x = 0; x < n; ++x)
    for (int reached : influence_set(scene, root, root.objects[x], settings, margin))
      parent[find_root(parent, slot_of(root, reached))] = find_root(parent, x);
  std::vector<std::vector<int>> piles;
  std::vector<int> pile_of_root(n, -1);
  for (int i = 0; i < n; ++i) {  // slots ascend with object indices: piles come out in first-object order
    int& pile = pile_of_root[find_root(parent, i)];
    if (pile < 0) {
      pile = static_cast<int>(piles.size());
      piles.emplace_back();
    }
    piles[pile].push_back(root.objects[i]);
  }
  return piles;
}

Configuration restricted(const Configuration& configuration, const std::vector<int>& objects) {
  Configuration out;
  for (std::size_t i = 0; i < configuration.objects.size(); ++i)
    if (std::binary_search(objects.begin(), objects.end(), configuration.objects[i])) {
      out.objects.push_back(configuration.objects[i]);
      out.poses.push_back(configuration.poses[i]);
    }
  return out;
}

PileSimulator::PileSimulator(const Scene& scene, const Simulator& inner, Configuration others,
                             LocalitySettings locality)
    : scene_(scene),
      inner_(inner),
      others_(std::move(others)),
      other_boxes_(object_boxes(scene, others_)),
      locality_(locality) {}

Outcome PileSimulator::simulate(const Job& job) const {
  Job pile_job = job;
  pile_job.context = merged(job.context, others_);
  Outcome out = inner_.simulate(pile_job);
  if (!out.dropped.empty()) {  // its path out of the workspace is not followed: assume the worst
    if (independent_.exchange(false)) {
      const std::lock_guard<std::mutex> lock(breach_mutex_);
      breach_ = "removing '" + scene_.objects[job.active].name + "' made '" +
                scene_.objects[out.dropped[0].object].name +
                "' fall out of the workspace, past what the piles' independence can vouch for";
    }
    return out;
  }
  for (std::size_t k = 0; k < out.child.objects.size(); ++k) {
    const int object = out.child.objects[k];
    const int slot = slot_of(job.configuration, object);
    if (slot < 0) continue;
    const Pose& from = job.configuration.poses[slot];
    const Pose& to = out.child.poses[k];
    if (stayed_at_rest(from, to, locality_)) continue;
    const Eigen::AlignedBox3d start = object_box(scene_, object, from);
    const Eigen::AlignedBox3d travelled = start.merged(object_box(scene_, object, to));
    for (std::size_t i = 0; i < other_boxes_.size(); ++i)
      if (within(start, other_boxes_[i], locality_.margin) || within(travelled, other_boxes_[i], locality_.margin)) {
        if (independent_.exchange(false)) {
          const std::lock_guard<std::mutex> lock(breach_mutex_);
          breach_ = "removing '" + scene_.objects[job.active].name + "' moved '" + scene_.objects[object].name +
                    "' within reach of '" + scene_.objects[others_.objects[i]].name + "' of another pile";
        }
        return out;
      }
  }
  return out;
}

std::string PileSimulator::breach() const {
  const std::lock_guard<std::mutex> lock(breach_mutex_);
  return breach_;
}

}  // namespace sda
