// Perceived poses made physical before they settle: objects pushed out of each other and out of
// the environment. Perception noise leaves neighbours millimetres inside each other; a contact
// model turns that overlap into a spring force that throws them apart, so the settled copy says
// more about the noise than about the pile (docs/benchmark.md#pushed-apart-noisy-copies-rest).
#pragma once

#include <vector>

#include "common/geometry/convex_overlap.h"
#include "common/geometry/pose.h"
#include "common/scene/environment_overlap.h"
#include "common/scene/scene.h"

namespace sda {

struct Depenetration {
  std::vector<Pose> poses;    // the objects' poses, translated; orientations are kept
  double deepest_before = 0;  // [m] the deepest overlap as perceived
  double deepest_after = 0;   // [m] what is left: ≤ kept unless the rounds ran out
  int rounds = 0;             // passes over every pair made
};

// Every overlap deeper than `kept` [m] is reduced to half of it by translations along its
// shortest way out: two objects each move half of that, an object in the environment moves all
// of it. Pushing one pair apart can push another together, so passes repeat until none is deeper
// than kept, at most `max_rounds` of them. The environment and each object's hull are prepared
// once (a meshed shelf has thousands of triangles), so one instance serves every settle of a
// scene, from any thread.
class Depenetrator {
 public:
  explicit Depenetrator(const Scene& scene);  // its environment is borrowed: the scene must outlive this

  // `poses[i]` is the pose of scene.objects[objects[i]].
  Depenetration operator()(const std::vector<int>& objects, std::vector<Pose> poses, double kept,
                           int max_rounds = 100) const;

 private:
  EnvironmentOverlap environment_;
  std::vector<ConvexPolytope> hulls_;  // per scene object, in its own frame
};

}  // namespace sda
