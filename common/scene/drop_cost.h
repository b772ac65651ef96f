// What it costs when an object falls out of the workspace, with finite drops (docs/costs.md#drops).
#pragma once

#include "common/scene/scene.h"

namespace sda {

inline constexpr double kGravity = 9.81;  // [m/s²]

// The least height [m] a shape's centroid can rest at on a floor, lying on its flattest side:
// its smallest half-extent along a body axis. Computed once per object: a mesh's is a pass
// over its vertices.
double resting_height(const Shape& shape);

// The height [m] an object's centre, standing at `z`, falls: to where it comes to rest
// (`resting_height` above the scene's drop floor, by default the workspace's bottom); never
// negative.
double fall_height(const Scene& scene, double resting_height, double z);

// fragility · (max(1, threshold) + m·g·h / reference_energy). At least 1, so that a step that
// drops d objects costs at least the d steps it saves the robot and the search's bound (one per
// step still to come) stays admissible; at least the threshold of significant movement, because
// a fall is never less than significant.
double drop_cost(const Scene& scene, int object, double fall_height);

}  // namespace sda
