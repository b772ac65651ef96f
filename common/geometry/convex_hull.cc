#include "common/geometry/convex_hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace sda {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// True when the points span a 3-D volume (not all on one plane); convex_hull_3 gives no
// closed mesh otherwise.
bool spans_volume(const std::vector<Point>& pts) {
  if (pts.size() < 4) return false;
  std::size_t b = 1;
  while (b < pts.size() && pts[b] == pts[0]) ++b;
  std::size_t c = b + 1;
  while (c < pts.size() && CGAL::collinear(pts[0], pts[b], pts[c])) ++c;
  for (std::size_t d = c + 1; d < pts.size(); ++d)
    if (!CGAL::coplanar(pts[0], pts[b], pts[c], pts[d])) return true;
  return false;
}

bool hull_mesh(const std::vector<Eigen::Vector3d>& points, Mesh& mesh) {
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  if (!spans_volume(pts)) return false;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  return true;
}

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Sum of signed tetrahedra, exactly. convex_hull_3 returns the same hull with its faces in an
// order (and its flat faces triangulated in a way) that depends on memory addresses, so a
// floating-point sum differed in the last bits between runs. Corners are snapped to an absolute
// grid of 2⁻³⁰ m (1 nm) and the determinants summed in 128-bit integers: the exact volume of the
// same solid, however it is cut up, so every run gives the same bits.
__extension__ typedef __int128 Int;         // GCC and Clang
constexpr double kGrid = 1073741824.0;      // 2^30 per metre
constexpr double kMaxSpan = 68719476736.0;  // 2^36 grid units (64 m): keeps every sum below 2^127

Int snap(double metres) { return static_cast<Int>(static_cast<long long>(std::nearbyint(metres * kGrid))); }

double mesh_volume(const Mesh& mesh) {
  const Point& o = mesh.point(*mesh.vertices().begin());
  const std::array<Int, 3> origin{snap(o.x()), snap(o.y()), snap(o.z())};
  Int six_volume = 0;
  for (auto f : mesh.faces()) {
    std::array<std::array<Int, 3>, 3> c{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const Point& p = mesh.point(v);
      for (int k = 0; k < 3; ++k) {
        if (!(std::abs(p[k] - o[k]) * kGrid < kMaxSpan)) throw std::overflow_error("convex hull wider than 64 m");
        c[i][k] = snap(p[k]) - origin[k];
      }
      ++i;
    }
    six_volume += c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) -
                  c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) + c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
  }
  return static_cast<double>(six_volume) / (6.0 * kGrid * kGrid * kGrid);
}

}  // namespace

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points) {
  ConvexHull hull;
  Mesh mesh;
  if (!hull_mesh(points, mesh)) return hull;
  for (auto v : mesh.vertices()) hull.vertices.push_back(to_eigen(mesh.point(v)));
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[i++] = static_cast<int>(v.idx());
    hull.triangles.push_back(t);
  }
  hull.volume = mesh_volume(mesh);
  return hull;
}

double convex_hull_volume(const std::vector<Eigen::Vector3d>& points) {
  Mesh mesh;
  return hull_mesh(points, mesh) ? mesh_volume(mesh) : 0.0;
}

}  // namespace sda
