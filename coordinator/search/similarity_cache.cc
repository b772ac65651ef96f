#include "coordinator/search/similarity_cache.h"

namespace sda {

bool similar(const Configuration& a, const Configuration& b, const SimilarityTolerance& tolerance) {
  if (a.objects != b.objects) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    if ((a.poses[i].position - b.poses[i].position).norm() > tolerance.position) return false;
    if (a.poses[i].orientation.angularDistance(b.poses[i].orientation) > tolerance.angle) return false;
  }
  return true;
}

const Outcome* SimilarityCache::find(const Configuration& configuration, int active) const {
  auto it = entries_.find({configuration.objects, active});
  if (it == entries_.end()) return nullptr;
  for (const Entry& e : it->second)
    if (similar(e.configuration, configuration, tolerance_)) return &e.outcome;
  return nullptr;
}

void SimilarityCache::store(const Configuration& configuration, int active, const Outcome& outcome) {
  auto& list = entries_[{configuration.objects, active}];
  for (Entry& e : list)
    if (similar(e.configuration, configuration, tolerance_)) {
      e.outcome = outcome;
      return;
    }
  list.push_back({configuration, outcome});
  ++size_;
}

}  // namespace sda
