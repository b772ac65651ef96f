#include "common/scene/mass_properties.h"

#include <Eigen/Geometry>

#include "common/util/overloaded.h"

namespace sda {
namespace {

// Second moment ∫ x xᵀ dV of a closed surface's volume, summed over tetrahedra from the origin
// (canonical tetrahedron covariance: det(A)/120 · A (1 + I) Aᵀ).
Eigen::Matrix3d covariance(const TriangleMesh& mesh) {
  Eigen::Matrix3d canonical;
  canonical << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    Eigen::Matrix3d a;
    a << mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]];
    c += a.determinant() / 120.0 * a * canonical * a.transpose();
  }
  return c;
}

}  // namespace

Eigen::Matrix3d unit_inertia(const Shape& shape) {
  return std::visit(
      Overloaded{[](const BoxShape& b) {
                   const Eigen::Vector3d s2 = b.size.cwiseProduct(b.size);
                   const Eigen::Vector3d d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
                   return Eigen::Matrix3d((d / 12.0).asDiagonal());
                 },
                 [](const CylinderShape& c) {
                   const double side = (3 * c.radius * c.radius + c.length * c.length) / 12.0;
                   return Eigen::Matrix3d(Eigen::Vector3d(side, side, c.radius * c.radius / 2).asDiagonal());
                 },
                 [](const MeshShape& m) {
                   // The mesh is centroidal, so no parallel-axis shift is needed.
                   const Eigen::Matrix3d c = covariance(m.mesh) / signed_volume(m.mesh);
                   return Eigen::Matrix3d(c.trace() * Eigen::Matrix3d::Identity() - c);
                 }},
      shape);
}

}  // namespace sda
