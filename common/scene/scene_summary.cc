#include "common/scene/scene_summary.h"

#include <Eigen/Geometry>
#include <cstdio>

#include <string>
#include "common/util/overloaded.h"

#include "common/scene/scene_checks.h"

namespace sda {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.3f %.3f %.3f]", v.x(), v.y(), v.z());
  return buf;
}

std::string describe_part(const EnvironmentPart& part) {
  return std::visit(
      Overloaded{[](const PlaneShape& p) {
                   char buf[96];
                   std::snprintf(buf, sizeof buf, "plane normal %s offset %.3f", vec(p.normal).c_str(), p.offset);
                   return std::string(buf);
                 },
                 [&](const BoxShape& b) { return describe(Shape{b}) + " at " + vec(part.pose.position); },
                 [&](const MeshShape& m) { return describe(Shape{m}) + " at " + vec(part.pose.position); }},
      part.geometry);
}

}  // namespace

void print_scene_summary(const Scene& scene, std::ostream& out) {
  out << "scene " << scene.name << " (" << scene.source << ")\n";
  if (!scene.description.empty()) out << "  " << scene.description << "\n";
  double total_mass = 0;
  out << "objects: " << scene.objects.size() << "\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-14s %-34s %8s %10s %8s  %s\n", "name", "shape", "mass kg", "volume m3",
                "friction", "bounding box min .. max [m]");
  out << line;
  for (const auto& o : scene.objects) {
    Eigen::AlignedBox3d box;
    for (const auto& p : world_hull_points(o)) box.extend(p);
    std::snprintf(line, sizeof line, "  %-14s %-34s %8.3f %10.5f %8.2f  %s .. %s\n", o.name.c_str(),
                  describe(o.shape).c_str(), o.mass, volume(o.shape), o.friction, vec(box.min()).c_str(),
                  vec(box.max()).c_str());
    out << line;
    total_mass += o.mass;
  }
  std::snprintf(line, sizeof line, "  total mass %.3f kg\n", total_mass);
  out << line;
  out << "environment: " << scene.environment.size() << "\n";
  for (const auto& part : scene.environment) out << "  " << part.name << ": " << describe_part(part) << "\n";
  out << "workspace: " << vec(scene.workspace.min) << " .. " << vec(scene.workspace.max) << "\n";
  out << "access: from " << vec(scene.access.direction) << "\n";
  std::snprintf(line, sizeof line, "gripper: %s, %.2f m/s, stops at %g N\n", describe(Shape{scene.gripper.box}).c_str(),
                scene.gripper.speed, scene.gripper.force_limit);
  out << line;
  const auto& w = scene.planner.weights;
  std::snprintf(line, sizeof line, "planner defaults: %s, weights [%g %g %g %g %g %g], threshold %g\n",
                std::string(to_string(scene.planner.cost)).c_str(), w[0], w[1], w[2], w[3], w[4], w[5],
                scene.planner.threshold);
  out << line;
}

}  // namespace sda
