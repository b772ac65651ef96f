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

}  // namespace sda
