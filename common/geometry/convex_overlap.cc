#include "common/geometry/convex_overlap.h"

#include <algorithm>
#include <limits>

#include "common/geometry/convex_hull.h"

namespace sda {
namespace {

// Unit direction with a canonical sign, so that u and −u count once.
Eigen::Vector3d canonical(Eigen::Vector3d u) {
  u.normalize();
  for (int i = 0; i < 3; ++i)
    if (std::abs(u[i]) > 1e-12) return u[i] < 0 ? Eigen::Vector3d(-u) : u;
  return u;
}

void add_unique(std::vector<Eigen::Vector3d>& directions, const Eigen::Vector3d& d) {
  if (d.norm() < 1e-12) return;
  const Eigen::Vector3d u = canonical(d);
  for (const auto& e : directions)
    if ((e - u).squaredNorm() < 1e-18) return;
  directions.push_back(u);
}

// Overlap of the two projections on `axis`; negative when there is a gap.
double overlap_along(const ConvexPolytope& a, const ConvexPolytope& b, const Eigen::Vector3d& axis) {
  double a_min = std::numeric_limits<double>::infinity(), a_max = -a_min, b_min = a_min, b_max = -a_min;
  for (const auto& v : a.vertices) {
    const double s = v.dot(axis);
    a_min = std::min(a_min, s);
    a_max = std::max(a_max, s);
  }
  for (const auto& v : b.vertices) {
    const double s = v.dot(axis);
    b_min = std::min(b_min, s);
    b_max = std::max(b_max, s);
  }
  return std::min(a_max - b_min, b_max - a_min);
}

}  // namespace

ConvexPolytope convex_polytope(const std::vector<Eigen::Vector3d>& points) {
  ConvexPolytope p;
  const ConvexHull hull = convex_hull(points);
  p.vertices = hull.vertices;
  for (const auto& t : hull.triangles) {
    const auto& a = hull.vertices[t[0]];
    const auto& b = hull.vertices[t[1]];
    const auto& c = hull.vertices[t[2]];
    add_unique(p.face_normals, (b - a).cross(c - a));
    add_unique(p.edge_directions, b - a);
    add_unique(p.edge_directions, c - b);
    add_unique(p.edge_directions, a - c);
  }
  for (const auto& v : p.vertices) p.bounds.extend(v);
  return p;
}

ConvexPolytope triangle_polytope(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  ConvexPolytope p;
  p.vertices = {a, b, c};
  add_unique(p.face_normals, (b - a).cross(c - a));
  add_unique(p.edge_directions, b - a);
  add_unique(p.edge_directions, c - b);
  add_unique(p.edge_directions, a - c);
  // A triangle's in-plane edge normals separate it from things beside it.
  for (const auto& e : std::vector<Eigen::Vector3d>(p.edge_directions))
    for (const auto& n : std::vector<Eigen::Vector3d>(p.face_normals)) add_unique(p.face_normals, e.cross(n));
  for (const auto& v : p.vertices) p.bounds.extend(v);
  return p;
}

double penetration_depth(const ConvexPolytope& a, const ConvexPolytope& b) {
  if (a.vertices.empty() || b.vertices.empty()) return -std::numeric_limits<double>::infinity();
  double depth = std::numeric_limits<double>::infinity();
  auto consider = [&](const Eigen::Vector3d& axis) {
    depth = std::min(depth, overlap_along(a, b, axis));
    return depth <= 0;  // a separating axis: no need to look further
  };
  for (const auto& n : a.face_normals)
    if (consider(n)) return depth;
  for (const auto& n : b.face_normals)
    if (consider(n)) return depth;
  for (const auto& ea : a.edge_directions)
    for (const auto& eb : b.edge_directions) {
      const Eigen::Vector3d axis = ea.cross(eb);
      const double length = axis.norm();
      if (length > 1e-9 && consider(axis / length)) return depth;
    }
  return depth;
}

}  // namespace sda
