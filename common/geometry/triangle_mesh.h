// A closed triangle surface and the mass properties that follow from it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace sda {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      // [m]
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise seen from outside
};

// Volume enclosed by the surface [m³]; negative when the triangles wind inwards.
double signed_volume(const TriangleMesh& mesh);
// Centre of the enclosed volume (uniform density) [m]. Requires a non-zero volume.
Eigen::Vector3d volume_centroid(const TriangleMesh& mesh);
// Edges not shared by exactly two triangles: 0 for a closed, manifold surface.
int count_open_edges(const TriangleMesh& mesh);
// Reverses every triangle's winding (turns an inside-out surface the right way round).
void flip_winding(TriangleMesh& mesh);
void translate(TriangleMesh& mesh, const Eigen::Vector3d& offset);
// The largest edge of the vertices' axis-aligned bounding box [m]; 0 for no vertices.
double max_extent(const TriangleMesh& mesh);

}  // namespace sda
