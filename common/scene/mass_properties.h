// Inertia of the object shapes for uniform density, about their centroid (the object frame).
#pragma once

#include <Eigen/Core>

#include "common/scene/shape.h"

namespace sda {

// Inertia per unit mass [m²] about the object frame's origin, in the object frame.
Eigen::Matrix3d unit_inertia(const Shape& shape);

}  // namespace sda
