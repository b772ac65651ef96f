// Smoke test: CGAL's convex_hull_3 through common/geometry/convex_hull.h.
#include <gtest/gtest.h>

#include "common/geometry/convex_hull.h"

namespace sda {
namespace {

TEST(CgalSmoke, HullOfACubeWithInteriorPointsHasTheCubesVolume) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 0.5);  // interior points are not corners
  points.emplace_back(0.2, 0.7, 0.1);
  const ConvexHull hull = convex_hull(points);
  EXPECT_NEAR(hull.volume, 1.0, 1e-12);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);  // a triangulated closed surface: F = 2V − 4
}

TEST(CgalSmoke, FlatPointsSpanNoVolume) {
  EXPECT_EQ(convex_hull_volume({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), 0.0);
  EXPECT_EQ(convex_hull_volume({{0, 0, 0}, {1, 1, 1}}), 0.0);
}

}  // namespace
}  // namespace sda
