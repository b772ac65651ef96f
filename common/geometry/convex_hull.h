// Convex hulls of point sets (CGAL's convex_hull_3 behind a plain interface).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace sda {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;      // the hull's corners, a subset of the input points
  std::vector<std::array<int, 3>> triangles;  // outward-facing, indices into vertices
  double volume = 0;                          // [m³]; 0 when the points span less than 3-D
};

// Hull of the points; a flat or smaller input gives an empty hull with volume 0.
ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points);
// The same volume, without building the vertex and triangle lists.
double convex_hull_volume(const std::vector<Eigen::Vector3d>& points);

}  // namespace sda
