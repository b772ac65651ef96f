// Tests worker/simbody/contact_meshes.h: the can mesh is a closed, outward-facing cylinder whose caps
// carry a standing can near its rim.
#include "worker/simbody/contact_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sda {
namespace {

using namespace SimTK;

constexpr double kRadius = 0.04, kHalfLength = 0.06;

TEST(CanMesh, IsAClosedCylinderFacingOutwards) {
  // ContactGeometry::TriangleMesh rejects a mesh that is not closed (every edge on two faces).
  const ContactGeometry::TriangleMesh mesh(can_mesh(kRadius, kHalfLength, 18, 3, 0.8));
  // 18 × 3 side quads and, per cap, an 18-triangle fan and 18 rim quads; a quad is two triangles.
  EXPECT_EQ(mesh.getNumFaces(), 18 * 3 * 2 + 2 * (18 + 18 * 2));
  // Divergence theorem: Σ v0 · (v1 × v2) / 6 over outward faces is the enclosed volume, that of
  // an 18-gon prism: (n/2) r² sin(2π/n) · length (1.2 % under the cylinder's).
  double volume = 0;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const Vec3& a = mesh.getVertexPosition(mesh.getFaceVertex(f, 0));
    const Vec3& b = mesh.getVertexPosition(mesh.getFaceVertex(f, 1));
    const Vec3& c = mesh.getVertexPosition(mesh.getFaceVertex(f, 2));
    volume += dot(a, cross(b, c)) / 6;
  }
  EXPECT_NEAR(volume, 9 * kRadius * kRadius * std::sin(2 * Pi / 18) * 2 * kHalfLength, 1e-9);
}

TEST(CanMesh, CapCentroidsReachNearTheRim) {
  // The elastic foundation pushes at face centroids, so a standing can is carried by the hull of
  // its bottom centroids: it tips when its weight passes that hull's edge, not the rim. In every
  // direction the hull reaches at least 0.85 r (a plain fan of triangles reaches only 2/3 r).
  const ContactGeometry::TriangleMesh mesh(can_mesh(kRadius, kHalfLength, 18, 3, 0.8));
  for (int k = 0; k < 36; ++k) {
    const Vec3 direction(std::cos(k * Pi / 18), std::sin(k * Pi / 18), 0);
    double reach = 0;
    for (int f = 0; f < mesh.getNumFaces(); ++f)
      if (mesh.getFaceNormal(f)[2] < -0.99) reach = std::max(reach, dot(mesh.findCentroid(f), direction));
    EXPECT_GT(reach, 0.85 * kRadius) << "direction " << k * 10 << "°";
  }
}

}  // namespace
}  // namespace sda
