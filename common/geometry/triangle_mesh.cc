#include "common/geometry/triangle_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <utility>

namespace sda {
namespace {

// Signed volume of the tetrahedron (origin, a, b, c), times 6.
double six_tet_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return a.dot(b.cross(c));
}

}  // namespace

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0;
  for (const auto& t : mesh.triangles)
    six_volume += six_tet_volume(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  return six_volume / 6.0;
}

Eigen::Vector3d volume_centroid(const TriangleMesh& mesh) {
  double six_volume = 0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    const double v = six_tet_volume(a, b, c);
    six_volume += v;
    weighted += v * (a + b + c) / 4.0;  // the tetrahedron's centroid, weighted by its volume
  }
  return weighted / six_volume;
}

int count_open_edges(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return static_cast<int>(std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second != 2; }));
}

void flip_winding(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

void translate(TriangleMesh& mesh, const Eigen::Vector3d& offset) {
  for (auto& v : mesh.vertices) v += offset;
}

double max_extent(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 0;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).maxCoeff();
}

}  // namespace sda
