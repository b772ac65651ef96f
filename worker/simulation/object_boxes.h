// World-aligned bounding boxes of objects, and "within reach" between them: the geometry that
// locality and independent piles share.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"

namespace sda {

// The box of the object's hull at `pose`.
Eigen::AlignedBox3d object_box(const Scene& scene, int object, const Pose& pose);
// Every object's box in a configuration, by slot.
std::vector<Eigen::AlignedBox3d> object_boxes(const Scene& scene, const Configuration& configuration);
// Closer than `margin` (overlapping boxes are at distance 0).
inline bool within(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, double margin) {
  return a.exteriorDistance(b) < margin;
}
// Slot of `object` in the configuration, or -1.
int slot_of(const Configuration& configuration, int object);

}  // namespace sda
