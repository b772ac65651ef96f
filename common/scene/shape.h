// The solid shapes an object can have, in the object's own (centroidal) frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "common/geometry/triangle_mesh.h"

namespace sda {

struct BoxShape {
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // full edge lengths along x, y, z [m]
};

struct CylinderShape {  // axis along the object's z, centred on the origin
  double radius = 0;    // [m]
  double length = 0;    // [m]
};

struct MeshShape {
  std::string file;   // as written in the scene file, for reports
  double scale = 1;   // applied to the file's coordinates
  TriangleMesh mesh;  // scaled, closed, outward, moved so that its volume centroid is the origin
  // The file's origin in this centred frame (minus the scaled file's centroid): where a scene
  // file's pose, which places the file, puts the shape.
  Eigen::Vector3d file_origin = Eigen::Vector3d::Zero();
};

using Shape = std::variant<BoxShape, CylinderShape, MeshShape>;

// Points on a cylinder's rim per end cap, for hulls and costs: the inscribed 64-gon has
// 64/(2π)·sin(2π/64) = 99.84 % of the circle's area.
inline constexpr int kCylinderRimPoints = 64;

double volume(const Shape& shape);  // exact for box and cylinder, enclosed volume for a mesh [m³]
// Points whose convex hull is the shape (a cylinder's is its two rims): the generator of the
// swept-volume costs and of the overlap checks.
std::vector<Eigen::Vector3d> hull_points(const Shape& shape);
// "box 0.40 × 0.30 × 0.30", "cylinder r 0.040 l 0.120", "mesh can.stl × 0.001 (412 triangles)"
std::string describe(const Shape& shape);

}  // namespace sda
