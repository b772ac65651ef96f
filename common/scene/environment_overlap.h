// The static environment prepared for overlap queries: how deep a convex body reaches into it.
#pragma once

#include <string>
#include <vector>

#include "common/geometry/convex_overlap.h"
#include "common/scene/scene.h"

namespace sda {

struct EnvironmentContact {
  double depth = -1;  // [m] deepest penetration; ≤ 0 when it touches nothing
  int part = -1;      // index into Scene::environment of that part, or -1
};

class EnvironmentOverlap {
 public:
  explicit EnvironmentOverlap(const std::vector<EnvironmentPart>& environment);

  EnvironmentContact deepest(const ConvexPolytope& body) const;
  // The least separation (convex_overlap.h) from any part: a lower bound on the distance to the
  // environment, negative when the body is in it; infinite with no environment.
  double clearance(const ConvexPolytope& body) const;
  // Depth into one part.
  double depth(const ConvexPolytope& body, std::size_t part) const;
  // The translation that leaves `body` in no part deeper than `kept` [m]: out of a plane along
  // its normal, out of a box the shortest way, out of a mesh along its faces' outward normals
  // (a triangle's shortest way out may be sideways, into the next triangle). Parts are taken in
  // turn, each after the last's push, so that a corner pushes out of both walls.
  Eigen::Vector3d push_out(ConvexPolytope body, double kept) const;

 private:
  const std::vector<EnvironmentPart>* parts_;          // borrowed
  std::vector<std::vector<ConvexPolytope>> pieces_;    // per part: its box, or its mesh's triangles, in world
  std::vector<std::vector<Eigen::Vector3d>> outward_;  // per mesh part: each triangle's outward unit normal
};

}  // namespace sda
