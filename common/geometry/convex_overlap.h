// How deeply two convex polytopes overlap, by the separating-axis theorem.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "common/geometry/pose.h"

namespace sda {

// A convex polytope in the form the separating-axis test wants.
struct ConvexPolytope {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> face_normals;     // unit, one per distinct face direction
  std::vector<Eigen::Vector3d> edge_directions;  // unit, one per distinct edge direction
  Eigen::AlignedBox3d bounds;
};

// The hull of `points`; empty (no vertices) when they span no volume.
ConvexPolytope convex_polytope(const std::vector<Eigen::Vector3d>& points);
// The widest gap between two boxes along a coordinate axis; negative when they overlap on every
// axis. Bodies inside them are at least this far apart (separation() ≥ it): a cheap first test.
inline double bounds_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (a.min() - b.max()).cwiseMax(b.min() - a.max()).maxCoeff();
}

// `p`, given in a body's frame, placed at `pose`: no hull is computed again.
ConvexPolytope placed(const ConvexPolytope& p, const Pose& pose);
// `p` moved by `t` in place: its vertices and bounds (directions do not change).
void translate(ConvexPolytope& p, const Eigen::Vector3d& t);
// A single triangle (a face of an environment mesh).
ConvexPolytope triangle_polytope(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// Penetration depth [m]: the shortest translation that separates them. ≤ 0 when they do not
// overlap (touching gives 0). Exact for polytopes: the minimum over face normals and edge-pair
// cross products is the minimum over all directions.
double penetration_depth(const ConvexPolytope& a, const ConvexPolytope& b);

// The same depth with its direction: moving b by depth·axis (a unit vector) separates them.
struct Penetration {
  double depth = 0;  // [m]; ≤ 0 when they do not overlap
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
};
Penetration penetration(const ConvexPolytope& a, const ConvexPolytope& b);

// The widest gap between them over the same axes: a lower bound on their distance, exact for two
// boxes side by side; minus the penetration depth when they overlap. Dearer: it tests every axis.
double separation(const ConvexPolytope& a, const ConvexPolytope& b);

}  // namespace sda
