#include "worker/simbody/contact_meshes.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

namespace sda {

using namespace SimTK;

PolygonalMesh brick_mesh(const Vec3& half, double face) {
  const int resolution = std::clamp(static_cast<int>(max(half) / face + 0.5), 1, 16);
  return PolygonalMesh::createBrickMesh(half, resolution);
}

PolygonalMesh can_mesh(double radius, double half_length, int sides, int segments, double rim_ring) {
  PolygonalMesh mesh;
  auto ring = [&](double r, double z) {
    const int first = mesh.getNumVertices();
    for (int a = 0; a < sides; ++a) {
      const double angle = Pi / 2 + 2 * Pi * a / sides;  // a vertex on +y, as Simbody's cylinder mesh
      mesh.addVertex(Vec3(r * std::cos(angle), r * std::sin(angle), z));
    }
    return first;
  };
  // Vertex `a` of a ring, wrapping around. Angles grow anticlockwise seen from +z, and faces
  // list their vertices anticlockwise seen from outside.
  auto at = [sides](int first, int a) { return first + a % sides; };
  auto face = [&mesh](std::initializer_list<int> vertices) {
    Array_<int> f(vertices.begin(), vertices.end());
    mesh.addFace(f);
  };

  std::vector<int> rims;
  for (int k = 0; k <= segments; ++k) rims.push_back(ring(radius, -half_length + 2 * half_length * k / segments));
  for (int k = 0; k < segments; ++k)
    for (int a = 0; a < sides; ++a)
      face({at(rims[k], a), at(rims[k], a + 1), at(rims[k + 1], a + 1), at(rims[k + 1], a)});

  for (const double z : {-half_length, half_length}) {
    const bool top = z > 0;
    const int rim = top ? rims.back() : rims.front();
    const int inner = ring(rim_ring * radius, z);
    const int centre = mesh.addVertex(Vec3(0, 0, z));
    for (int a = 0; a < sides; ++a) {
      if (top) {
        face({centre, at(inner, a), at(inner, a + 1)});
        face({at(inner, a), at(rim, a), at(rim, a + 1), at(inner, a + 1)});
      } else {
        face({centre, at(inner, a + 1), at(inner, a)});
        face({at(inner, a), at(inner, a + 1), at(rim, a + 1), at(rim, a)});
      }
    }
  }
  return mesh;
}

}  // namespace sda
