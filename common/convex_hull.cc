#include "common/convex_hull.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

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

// Sum of signed tetrahedra from the first vertex: exact for a closed, outward mesh.
double mesh_volume(const Mesh& mesh) {
  const Eigen::Vector3d origin = to_eigen(mesh.point(*mesh.vertices().begin()));
  double six_volume = 0;
  for (auto f : mesh.faces()) {
    std::array<Eigen::Vector3d, 3> c;
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) c[i++] = to_eigen(mesh.point(v)) - origin;
    six_volume += c[0].dot(c[1].cross(c[2]));
  }
  return six_volume / 6.0;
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
