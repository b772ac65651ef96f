#include "common/scene/shape.h"

#include <cmath>
#include <cstdio>

#include "common/util/overloaded.h"

namespace sda {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

double volume(const Shape& shape) {
  return std::visit(Overloaded{[](const BoxShape& b) { return b.size.prod(); },
                               [](const CylinderShape& c) { return M_PI * c.radius * c.radius * c.length; },
                               [](const MeshShape& m) { return signed_volume(m.mesh); }},
                    shape);
}

std::vector<Eigen::Vector3d> hull_points(const Shape& shape) {
  return std::visit(Overloaded{[](const BoxShape& b) {
                                 std::vector<Eigen::Vector3d> corners;
                                 const Eigen::Vector3d h = b.size / 2;
                                 for (int i = 0; i < 8; ++i)
                                   corners.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                                        (i & 4) ? h.z() : -h.z());
                                 return corners;
                               },
                               [](const CylinderShape& c) {
                                 std::vector<Eigen::Vector3d> rims;
                                 for (int i = 0; i < kCylinderRimPoints; ++i) {
                                   const double a = 2 * M_PI * i / kCylinderRimPoints;
                                   for (double z : {-c.length / 2, c.length / 2})
                                     rims.emplace_back(c.radius * std::cos(a), c.radius * std::sin(a), z);
                                 }
                                 return rims;
                               },
                               [](const MeshShape& m) { return m.mesh.vertices; }},
                    shape);
}

std::string describe(const Shape& shape) {
  return std::visit(
      Overloaded{[](const BoxShape& b) { return format("box %.3f x %.3f x %.3f", b.size.x(), b.size.y(), b.size.z()); },
                 [](const CylinderShape& c) { return format("cylinder r %.3f l %.3f", c.radius, c.length); },
                 [](const MeshShape& m) {
                   return "mesh " + m.file +
                          format(" x %g (%.0f triangles)", m.scale, static_cast<double>(m.mesh.triangles.size()));
                 }},
      shape);
}

}  // namespace sda
