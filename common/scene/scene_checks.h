// Checks of a parsed scene's starting geometry: what cannot be simulated as given.
#pragma once

#include <vector>

#include "common/scene/scene.h"
#include "common/scene/scene_error.h"

namespace sda {

// How deep objects may overlap each other or the environment at the start [m]. Perceived poses
// are never exact and contact settles a millimetre or two; more than this is a wrong scene.
inline constexpr double kStartOverlapTolerance = 0.002;

// Objects overlapping each other or the environment by more than kStartOverlapTolerance, lying
// inside an environment mesh, or reaching outside the workspace by more than the tolerance.
// `object_lines[i]`, when given, is the line of objects[i] in the source file.
std::vector<SceneProblem> geometric_problems(const Scene& scene, const std::vector<int>& object_lines = {});

// The deepest that two objects, or an object and the environment, overlap: what a settled pile's
// contacts sank, for `sda scene generate` to report. Depth 0 and empty names when none overlap.
struct DeepestOverlap {
  double depth = 0;    // [m]
  std::string object;  // the object's name
  std::string other;   // "object 'b'" or "environment part 'floor'"
};
DeepestOverlap deepest_overlap(const Scene& scene);

// Every corner of the object's hull points in world coordinates.
std::vector<Eigen::Vector3d> world_hull_points(const SceneObject& object);

}  // namespace sda
