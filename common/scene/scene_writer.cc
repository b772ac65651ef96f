#include "common/scene/scene_writer.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/util/overloaded.h"

namespace sda {
namespace {

std::string number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;  // 0.500000 → 0.5: shorter files that still read back to the digit
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string vector3(const Eigen::Vector3d& v, int decimals = 6) {
  return "[" + number(v.x(), decimals) + ", " + number(v.y(), decimals) + ", " + number(v.z(), decimals) + "]";
}

std::string pose(const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return "{xyz: " + vector3(p.position) + ", quat_wxyz: [" + number(q.w(), 9) + ", " + number(q.x(), 9) + ", " +
         number(q.y(), 9) + ", " + number(q.z(), 9) + "]}";
}

// A YAML double-quoted string: names such as "0" must stay strings.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Where a scene file places a shape: a mesh's pose is its file's origin, not its centroid.
Pose file_pose(const Shape& s, const Pose& centred) {
  Pose p = centred;
  if (const auto* m = std::get_if<MeshShape>(&s)) p.position += centred.orientation * m->file_origin;
  return p;
}

std::string shape(const Shape& s) {
  return std::visit(
      Overloaded{
          [](const BoxShape& b) { return "box: {size: " + vector3(b.size) + "}"; },
          [](const CylinderShape& c) {
            return "cylinder: {radius: " + number(c.radius, 6) + ", length: " + number(c.length, 6) + "}";
          },
          [](const MeshShape& m) { return "mesh: {file: " + quoted(m.file) + ", scale: " + number(m.scale, 9) + "}"; },
      },
      s);
}

}  // namespace

std::string scene_yaml(const Scene& scene) {
  std::ostringstream out;
  out << "name: " << quoted(scene.name) << "\n";
  if (!scene.description.empty()) out << "description: " << quoted(scene.description) << "\n";
  if (!scene.settled_with.empty()) out << "settled_with: " << scene.settled_with << "\n";
  if (!scene.settled_settings.empty()) {
    out << "settled_settings: {";
    for (std::size_t i = 0; i < scene.settled_settings.size(); ++i)
      out << (i ? ", " : "") << scene.settled_settings[i].first << ": " << number(scene.settled_settings[i].second, 9);
    out << "}\n";
  }
  out << "environment:\n";
  for (const auto& part : scene.environment) {
    out << "  - {name: " << quoted(part.name) << ", ";
    std::visit(Overloaded{
                   [&](const PlaneShape& p) {
                     out << "plane: {normal: " << vector3(p.normal, 9) << ", offset: " << number(p.offset, 6) << "}";
                   },
                   [&](const BoxShape& b) { out << shape(b) << ", pose: " << pose(part.pose); },
                   [&](const MeshShape& m) { out << shape(m) << ", pose: " << pose(file_pose(m, part.pose)); },
               },
               part.geometry);
    out << ", friction: " << number(part.friction, 6) << "}\n";
  }
  out << "workspace: {min: " << vector3(scene.workspace.min) << ", max: " << vector3(scene.workspace.max) << "}\n";
  out << "access: {direction: " << vector3(scene.access.direction, 9) << "}\n";
  out << "gripper: {" << shape(scene.gripper.box) << ", speed: " << number(scene.gripper.speed, 6)
      << ", force_limit: " << number(scene.gripper.force_limit, 6) << "}\n";
  out << "objects:\n";
  for (const auto& o : scene.objects)
    out << "  - {name: " << quoted(o.name) << ", " << shape(o.shape) << ", mass: " << number(o.mass, 6)
        << ", friction: " << number(o.friction, 6) << (o.fragility != 1 ? ", fragility: " + number(o.fragility, 9) : "")
        << ",\n     pose: " << pose(file_pose(o.shape, o.pose)) << "}\n";
  const PoseWeights& w = scene.planner.weights;
  out << "planner: {cost: " << to_string(scene.planner.cost) << ", weights: [";
  for (std::size_t i = 0; i < w.size(); ++i) out << (i ? ", " : "") << number(w[i], 9);
  out << "], threshold: " << number(scene.planner.threshold, 9) << "}\n";
  const DropSettings& d = scene.drops;
  if (d.floor || d.reference_energy != DropSettings{}.reference_energy) {
    out << "drops: {";
    if (d.floor) out << "floor: " << number(*d.floor, 9) << ", ";
    out << "reference_energy: " << number(d.reference_energy, 9) << "}\n";
  }
  return out.str();
}

void rebase_mesh_files(Scene& scene, const std::filesystem::path& from_dir, const std::filesystem::path& to_dir) {
  namespace fs = std::filesystem;
  const auto folder = [](const fs::path& p) { return fs::weakly_canonical(fs::absolute(p.empty() ? "." : p)); };
  const fs::path from = folder(from_dir), to = folder(to_dir);
  const auto rebase = [&](MeshShape& m) {
    if (fs::path(m.file).is_absolute()) return;
    m.file = fs::weakly_canonical(from / m.file).lexically_relative(to).generic_string();
  };
  for (auto& part : scene.environment)
    if (auto* m = std::get_if<MeshShape>(&part.geometry)) rebase(*m);
  for (auto& object : scene.objects)
    if (auto* m = std::get_if<MeshShape>(&object.shape)) rebase(*m);
}

}  // namespace sda
