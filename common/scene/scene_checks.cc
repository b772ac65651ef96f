#include "common/scene/scene_checks.h"

#include <cmath>
#include <cstdio>

#include "common/scene/environment_overlap.h"

namespace sda {
namespace {

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1000);
  return buf;
}

// Generalised winding number of `p` w.r.t. a closed outward surface: 1 inside, 0 outside.
double winding_number(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles,
                      const Eigen::Vector3d& p) {
  double solid_angle = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]] - p, b = vertices[t[1]] - p, c = vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    solid_angle += 2 * std::atan2(numerator, denominator);  // Van Oosterom & Strackee
  }
  return solid_angle / (4 * M_PI);
}

class Checker {
 public:
  Checker(const Scene& scene, const std::vector<int>& lines)
      : scene_(scene), lines_(lines), environment_(scene.environment) {
    for (const auto& o : scene.objects) hulls_.push_back(convex_polytope(world_hull_points(o)));
  }

  std::vector<SceneProblem> run() {
    for (std::size_t i = 0; i < hulls_.size(); ++i) {
      workspace(i);
      for (std::size_t j = i + 1; j < hulls_.size(); ++j) pair(i, j);
      for (std::size_t p = 0; p < scene_.environment.size(); ++p) environment(i, p);
    }
    return std::move(problems_);
  }
  const DeepestOverlap& deepest() const { return deepest_; }

 private:
  void report(std::size_t i, const std::string& message) {
    const int line = i < lines_.size() ? lines_[i] : 0;
    problems_.push_back(
        {scene_.source, line, "objects[" + std::to_string(i) + "]", "'" + scene_.objects[i].name + "' " + message});
  }

  void workspace(std::size_t i) {
    double outside = 0;
    const Workspace& w = scene_.workspace;
    for (const auto& v : hulls_[i].vertices)
      outside = std::max({outside, (w.min - v).maxCoeff(), (v - w.max).maxCoeff()});
    if (outside > kStartOverlapTolerance) report(i, "reaches " + mm(outside) + " outside the workspace");
  }

  void overlap(std::size_t i, double depth, const std::string& other) {
    if (depth > deepest_.depth) deepest_ = {depth, scene_.objects[i].name, other};
    if (depth > kStartOverlapTolerance)
      report(i,
             "overlaps " + other + " by " + mm(depth) + " at the start (tolerance " + mm(kStartOverlapTolerance) + ")");
  }

  void pair(std::size_t i, std::size_t j) {
    if (!hulls_[i].bounds.intersects(hulls_[j].bounds)) return;
    overlap(i, penetration_depth(hulls_[i], hulls_[j]), "object '" + scene_.objects[j].name + "'");
  }

  void environment(std::size_t i, std::size_t part_index) {
    const EnvironmentPart& part = scene_.environment[part_index];
    overlap(i, environment_.depth(hulls_[i], part_index), "environment part '" + part.name + "'");
    if (const auto* mesh = std::get_if<MeshShape>(&part.geometry)) {
      std::vector<Eigen::Vector3d> v = transformed(mesh->mesh.vertices, part.pose);
      if (winding_number(v, mesh->mesh.triangles, scene_.objects[i].pose.position) > 0.5)
        report(i, "lies inside environment part '" + part.name + "'");
    }
  }

  const Scene& scene_;
  const std::vector<int>& lines_;
  EnvironmentOverlap environment_;
  std::vector<ConvexPolytope> hulls_;
  std::vector<SceneProblem> problems_;
  DeepestOverlap deepest_;
};

}  // namespace

std::vector<Eigen::Vector3d> world_hull_points(const SceneObject& object) {
  return transformed(hull_points(object.shape), object.pose);
}

std::vector<SceneProblem> geometric_problems(const Scene& scene, const std::vector<int>& object_lines) {
  return Checker(scene, object_lines).run();
}

DeepestOverlap deepest_overlap(const Scene& scene) {
  const std::vector<int> no_lines;  // the checker keeps a reference
  Checker checker(scene, no_lines);
  checker.run();
  return checker.deepest();
}

}  // namespace sda
