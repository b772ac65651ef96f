#include "common/geometry/convex_overlap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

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

// The distinct directions of a polytope, kept in order of first appearance. Directions equal to
// 1e-9 are one: looked up by their rounded components, so a hull of 100k faces costs 100k
// lookups (a search through the list made a 200k-triangle mesh take 79 s).
class DirectionSet {
 public:
  explicit DirectionSet(std::vector<Eigen::Vector3d>& directions) : directions_(directions) {
    for (const auto& d : directions_) seen_.insert(cell(d));
  }
  void add(const Eigen::Vector3d& d) {
    if (d.norm() < 1e-12) return;
    const Eigen::Vector3d u = canonical(d);
    if (seen_.insert(cell(u)).second) directions_.push_back(u);
  }

 private:
  using Cell = std::array<std::int64_t, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::hash<std::int64_t>()(c[0] * 73856093 ^ c[1] * 19349663 ^ c[2] * 83492791);
    }
  };
  static Cell cell(const Eigen::Vector3d& u) {
    return {std::llround(u.x() * 1e9), std::llround(u.y() * 1e9), std::llround(u.z() * 1e9)};
  }
  std::vector<Eigen::Vector3d>& directions_;
  std::unordered_set<Cell, CellHash> seen_;
};

// Overlap of the two projections on `axis`; negative when there is a gap. `b_side`, when given,
// is set to +1 when b separates sooner moving along +axis, else −1.
double overlap_along(const ConvexPolytope& a, const ConvexPolytope& b, const Eigen::Vector3d& axis,
                     double* b_side = nullptr) {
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
  if (b_side) *b_side = a_max - b_min <= b_max - a_min ? 1.0 : -1.0;
  return std::min(a_max - b_min, b_max - a_min);
}

}  // namespace

ConvexPolytope convex_polytope(const std::vector<Eigen::Vector3d>& points) {
  ConvexPolytope p;
  const ConvexHull hull = convex_hull(points);
  p.vertices = hull.vertices;
  DirectionSet normals(p.face_normals), edges(p.edge_directions);
  for (const auto& t : hull.triangles) {
    const auto& a = hull.vertices[t[0]];
    const auto& b = hull.vertices[t[1]];
    const auto& c = hull.vertices[t[2]];
    normals.add((b - a).cross(c - a));
    edges.add(b - a);
    edges.add(c - b);
    edges.add(a - c);
  }
  for (const auto& v : p.vertices) p.bounds.extend(v);
  return p;
}

ConvexPolytope placed(const ConvexPolytope& p, const Pose& pose) {
  ConvexPolytope out;
  const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
  out.vertices.reserve(p.vertices.size());
  for (const auto& v : p.vertices) {
    out.vertices.push_back(r * v + pose.position);
    out.bounds.extend(out.vertices.back());
  }
  for (const auto& n : p.face_normals) out.face_normals.push_back(r * n);
  for (const auto& e : p.edge_directions) out.edge_directions.push_back(r * e);
  return out;
}

void translate(ConvexPolytope& p, const Eigen::Vector3d& t) {
  for (auto& v : p.vertices) v += t;
  p.bounds.translate(t);
}

ConvexPolytope triangle_polytope(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  ConvexPolytope p;
  p.vertices = {a, b, c};
  DirectionSet normals(p.face_normals), edges(p.edge_directions);
  normals.add((b - a).cross(c - a));
  edges.add(b - a);
  edges.add(c - b);
  edges.add(a - c);
  // A triangle's in-plane edge normals separate it from things beside it.
  for (const auto& e : std::vector<Eigen::Vector3d>(p.edge_directions))
    for (const auto& n : std::vector<Eigen::Vector3d>(p.face_normals)) normals.add(e.cross(n));
  for (const auto& v : p.vertices) p.bounds.extend(v);
  return p;
}

namespace {

// A few of `p`'s vertices, extreme along the 26 directions of a cube's faces, edges and corners
// (all of them for a small polytope). Their projection on any axis lies inside p's, so it
// bounds an axis's overlap from below at the cost of a few dozen vertices instead of all.
std::vector<Eigen::Vector3d> probes(const ConvexPolytope& p) {
  constexpr std::size_t kSmall = 64;
  if (p.vertices.size() <= kSmall) return p.vertices;
  std::vector<std::size_t> chosen;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        const Eigen::Vector3d d(x, y, z);
        std::size_t best = 0;
        for (std::size_t i = 1; i < p.vertices.size(); ++i)
          if (p.vertices[i].dot(d) > p.vertices[best].dot(d)) best = i;
        if (std::find(chosen.begin(), chosen.end(), best) == chosen.end()) chosen.push_back(best);
      }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i : chosen) out.push_back(p.vertices[i]);
  return out;
}

// The least overlap over the separating-axis candidates, with its axis turned the way b leaves;
// with `stop_when_separated`, the first non-positive one found. The polytope with fewer faces
// goes first, so that its few axes give a small overlap early; after that, an axis whose overlap
// the probes already bound from below by the least so far cannot lower it and is skipped. A hull
// of 100k faces against a box it touches took over 100 s when every axis projected every vertex.
Penetration least_overlap(const ConvexPolytope& a, const ConvexPolytope& b, bool stop_when_separated) {
  if (a.vertices.empty() || b.vertices.empty()) return {-std::numeric_limits<double>::infinity(), {}};
  const std::vector<Eigen::Vector3d> probes_a = probes(a), probes_b = probes(b);
  const ConvexPolytope probe_a{probes_a, {}, {}, {}}, probe_b{probes_b, {}, {}, {}};
  Penetration least{std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero()};
  auto consider = [&](const Eigen::Vector3d& axis) {
    if (std::isfinite(least.depth) && overlap_along(probe_a, probe_b, axis) >= least.depth) return false;
    double side = 1;
    const double overlap = overlap_along(a, b, axis, &side);
    if (overlap < least.depth) least = {overlap, side * axis};
    return stop_when_separated && least.depth <= 0;
  };
  const bool a_first = a.face_normals.size() <= b.face_normals.size();
  for (const auto& n : (a_first ? a : b).face_normals)
    if (consider(n)) return least;
  for (const auto& n : (a_first ? b : a).face_normals)
    if (consider(n)) return least;
  for (const auto& ea : a.edge_directions)
    for (const auto& eb : b.edge_directions) {
      const Eigen::Vector3d axis = ea.cross(eb);
      const double length = axis.norm();
      if (length > 1e-9 && consider(axis / length)) return least;
    }
  return least;
}

}  // namespace

double penetration_depth(const ConvexPolytope& a, const ConvexPolytope& b) { return least_overlap(a, b, true).depth; }

Penetration penetration(const ConvexPolytope& a, const ConvexPolytope& b) { return least_overlap(a, b, true); }

double separation(const ConvexPolytope& a, const ConvexPolytope& b) { return -least_overlap(a, b, false).depth; }

}  // namespace sda
