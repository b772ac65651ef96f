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

PileCertificate::PileCertificate(const Scene& scene, Configuration others, LocalitySettings locality)
    : scene_(scene), others_(std::move(others)), other_boxes_(object_boxes(scene, others_)), locality_(locality) {}

Job PileCertificate::in_context(const Job& job) const {
  Job in = job;
  in.context = merged(job.context, others_);
  return in;
}

void PileCertificate::check(const Job& job, const Outcome& out) const {
  // Where an object went, as far as the other piles are concerned: from its start to its end, or
  // to where it left the workspace (beyond it, it falls away from every pile).
  const auto reached = [&](int object, const Pose& to, bool fell) {
    const int slot = slot_of(job.configuration, object);
    if (slot < 0) return false;
    const Pose& from = job.configuration.poses[slot];
    if (stayed_at_rest(from, to, locality_)) return false;
    const Eigen::AlignedBox3d start = object_box(scene_, object, from);
    const Eigen::AlignedBox3d travelled = start.merged(object_box(scene_, object, to));
    for (std::size_t i = 0; i < other_boxes_.size(); ++i)
      if (within(start, other_boxes_[i], locality_.margin) || within(travelled, other_boxes_[i], locality_.margin)) {
        const std::string& name = scene_.objects[object].name;
        fail("removing '" + scene_.objects[job.active].name + "' " +
             (fell ? "made '" + name + "' fall out of the workspace" : "moved '" + name + "'") + " within reach of '" +
             scene_.objects[others_.objects[i]].name + "' of another pile");
        return true;
      }
    return false;
  };
  for (const Drop& drop : out.dropped)
    if (reached(drop.object, drop.left_at, true)) return;
  for (std::size_t k = 0; k < out.child.objects.size(); ++k)
    if (reached(out.child.objects[k], out.child.poses[k], false)) return;
}

void PileCertificate::fail(const std::string& why) const {
  if (!independent_.exchange(false)) return;  // the first failure is the one kept
  const std::lock_guard<std::mutex> lock(breach_mutex_);
  breach_ = why;
}

std::string PileCertificate::breach() const {
  const std::lock_guard<std::mutex> lock(breach_mutex_);
  return breach_;
}

Outcome PileSimulator::simulate(const Job& job) const {
  Outcome out = inner_.simulate(certificate_.in_context(job));
  certificate_.check(job, out);
  return out;
}

}  // namespace sda
