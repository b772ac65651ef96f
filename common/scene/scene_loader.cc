#include "common/scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/geometry/convex_hull.h"
#include "common/scene/mesh_file.h"
#include "common/scene/scene_checks.h"
#include "common/scene/yaml_reader.h"
#include "common/util/relative_path.h"

namespace sda {
namespace {

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

// Reads one scene's YAML tree into a Scene, recording problems instead of stopping at the first.
class SceneParser {
 public:
  SceneParser(const std::string& source, std::filesystem::path base_dir, MeshFiles meshes)
      : in_(source), base_dir_(std::move(base_dir)), meshes_(meshes) {}

  Scene parse(const YAML::Node& root) {
    Scene scene;
    if (!in_.expect_map(root, "",
                        {"name", "description", "settled_with", "settled_settings", "environment", "workspace",
                         "access", "gripper", "objects", "planner", "drops"}))
      return scene;
    scene.name = in_.text(root, "name", "", true).value_or("");
    scene.description = in_.text(root, "description", "", false).value_or("");
    scene.description.erase(scene.description.find_last_not_of(" \n") + 1);  // folded YAML ends in a newline
    scene.settled_with = in_.text(root, "settled_with", "", false).value_or("");
    if (!scene.settled_with.empty() && scene.settled_with != "simbody" && scene.settled_with != "mujoco")
      in_.problem(root["settled_with"], "settled_with",
                  "'" + scene.settled_with + "' is not an engine (simbody, mujoco)");
    if (root["settled_settings"]) settled_settings(root["settled_settings"], scene);
    if (root["environment"] && in_.expect_sequence(root["environment"], "environment"))
      for (std::size_t i = 0; i < root["environment"].size(); ++i)
        environment_part(root["environment"][i], item("environment", i), scene);
    workspace(root, scene.workspace);
    access(root, scene.access);
    if (root["gripper"]) gripper(root["gripper"], scene.gripper);
    objects(root, scene);
    if (root["planner"]) planner(root["planner"], scene.planner);
    if (root["drops"]) drops(root["drops"], scene.drops);
    return scene;
  }

  YamlReader& reader() { return in_; }
  const std::vector<int>& object_lines() const { return object_lines_; }

 private:
  void check_unique_name(const YAML::Node& map, const std::string& path, const std::string& name) {
    if (!name.empty() && !names_.insert(name).second)
      in_.problem(map["name"], join_path(path, "name"), "duplicate name '" + name + "'");
  }

  Pose pose(const YAML::Node& map, const std::string& path, bool required) {
    Pose p;
    const YAML::Node node = map["pose"];
    const std::string key = join_path(path, "pose");
    if (!node) {
      if (required) in_.problem(map, key, "missing (a pose {xyz, rpy_deg} is required)");
      return p;
    }
    if (!in_.expect_map(node, key, {"xyz", "rpy_deg", "quat_wxyz"})) return p;
    p.position = in_.vec3_in(node, "xyz", key, kCoordinateRange, true).value_or(Eigen::Vector3d::Zero());
    if (node["rpy_deg"] && node["quat_wxyz"]) in_.problem(node, key, "give either rpy_deg or quat_wxyz, not both");
    if (auto rpy = in_.vec3(node, "rpy_deg", key, false))
      p.orientation = quaternion_from_rpy({deg_to_rad(rpy->x()), deg_to_rad(rpy->y()), deg_to_rad(rpy->z())});
    if (auto q = in_.numbers(node, "quat_wxyz", key, 4, false)) {
      const Eigen::Vector4d wxyz((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
      if (wxyz.stableNorm() < 1e-9) {  // stableNorm: [1e300, 0, 0, 0] must not overflow to inf
        in_.problem(node["quat_wxyz"], join_path(key, "quat_wxyz"), "must not be zero");
      } else {
        const Eigen::Vector4d u = wxyz.stableNormalized();
        p.orientation = Eigen::Quaterniond(u[0], u[1], u[2], u[3]);
      }
    }
    return p;
  }

  std::optional<BoxShape> box(const YAML::Node& node, const std::string& path, const Range& edges) {
    if (!in_.expect_map(node, path, {"size"})) return std::nullopt;
    auto size = in_.vec3_in(node, "size", path, edges, true);
    if (!size) return std::nullopt;
    return BoxShape{*size};
  }

  std::optional<CylinderShape> cylinder(const YAML::Node& node, const std::string& path) {
    if (!in_.expect_map(node, path, {"radius", "length"})) return std::nullopt;
    auto r = in_.in_range(node, "radius", path, kLengthRange, true);
    auto l = in_.in_range(node, "length", path, kLengthRange, true);
    if (!r || !l) return std::nullopt;
    return CylinderShape{*r, *l};
  }

  // A closed, outward mesh moved to its volume centroid; `centroid` receives the offset so the
  // caller can keep the object where the file put it.
  std::optional<MeshShape> mesh(const YAML::Node& node, const std::string& path, const Range& extents,
                                Eigen::Vector3d& centroid) {
    if (!in_.expect_map(node, path, {"file", "scale"})) return std::nullopt;
    auto file = in_.text(node, "file", path, true);
    const double scale = in_.in_range(node, "scale", path, kMeshScaleRange, false).value_or(1.0);
    if (!file) return std::nullopt;
    MeshShape shape{*file, scale, {}};
    const YAML::Node at = node["file"];
    const std::string key = join_path(path, "file");
    if (meshes_ == MeshFiles::inside_base_dir && !stays_inside(*file)) {
      // Otherwise a bundle could have a worker open any local file, and say whether it loaded.
      in_.problem(at, key, "'" + *file + "' is outside the scene's folder (absolute, or with ..)");
      return std::nullopt;
    }
    try {
      shape.mesh = load_mesh_file(base_dir_ / *file, scale);
    } catch (const std::exception& e) {
      in_.problem(at, key, e.what());
      return std::nullopt;
    }
    if (const double extent = max_extent(shape.mesh); !(extent <= extents.max)) {
      in_.problem(at, key,
                  "mesh is " + std::to_string(extent) + " m across at scale " + std::to_string(scale) +
                      "; sizes must be in " + describe(extents));
      return std::nullopt;
    }
    if (const int open = count_open_edges(shape.mesh); open > 0) {
      in_.problem(at, key,
                  "mesh is not closed (" + std::to_string(open) +
                      " edges do not join exactly two triangles); contact and mass need a closed surface");
      return std::nullopt;
    }
    const double hull = convex_hull_volume(shape.mesh.vertices);
    double v = signed_volume(shape.mesh);
    if (hull <= 1e-12 || std::abs(v) <= 1e-12) {
      in_.problem(at, key, "mesh is degenerate: it encloses no volume");
      return std::nullopt;
    }
    if (v < 0) flip_winding(shape.mesh);  // inside-out files are common; the surface is still valid
    centroid = volume_centroid(shape.mesh);
    translate(shape.mesh, -centroid);
    shape.file_origin = -centroid;
    return shape;
  }

  void environment_part(const YAML::Node& node, const std::string& path, Scene& scene) {
    if (!in_.expect_map(node, path, {"name", "plane", "box", "mesh", "pose", "friction"})) return;
    EnvironmentPart part;
    part.name = in_.text(node, "name", path, true).value_or("");
    check_unique_name(node, path, part.name);
    part.pose = pose(node, path, false);
    part.friction = friction(node, path);
    const int kinds = !!node["plane"] + !!node["box"] + !!node["mesh"];
    if (kinds != 1) {
      in_.problem(node, path, "needs exactly one of plane, box, mesh");
      return;
    }
    if (node["plane"]) {
      const std::string key = join_path(path, "plane");
      if (!in_.expect_map(node["plane"], key, {"normal", "offset"})) return;
      auto normal = in_.vec3(node["plane"], "normal", key, true);
      auto offset = in_.in_range(node["plane"], "offset", key, kCoordinateRange, false);
      if (!normal) return;
      if (normal->stableNorm() < 1e-9) {
        in_.problem(node["plane"]["normal"], join_path(key, "normal"), "must not be zero");
        return;
      }
      if (node["pose"])
        in_.problem(node["pose"], join_path(path, "pose"), "a plane is given in world coordinates; remove the pose");
      part.geometry = PlaneShape{normal->stableNormalized(), offset.value_or(0.0)};
    } else if (node["box"]) {
      auto b = box(node["box"], join_path(path, "box"), kEnvironmentLengthRange);
      if (!b) return;
      part.geometry = *b;
    } else {
      Eigen::Vector3d centroid;
      auto m = mesh(node["mesh"], join_path(path, "mesh"), kEnvironmentLengthRange, centroid);
      if (!m) return;
      part.pose.position += part.pose.orientation * centroid;
      part.geometry = std::move(*m);
    }
    scene.environment.push_back(std::move(part));
  }

  double friction(const YAML::Node& node, const std::string& path) {
    return in_.in_range(node, "friction", path, kFrictionRange, false).value_or(kDefaultFriction);
  }

  void workspace(const YAML::Node& root, Workspace& w) {
    const YAML::Node node = root["workspace"];
    if (!node) {
      in_.problem(root, "workspace", "missing (a box {min, max} is required)");
      return;
    }
    if (!in_.expect_map(node, "workspace", {"min", "max"})) return;
    auto lo = in_.vec3_in(node, "min", "workspace", kCoordinateRange, true);
    auto hi = in_.vec3_in(node, "max", "workspace", kCoordinateRange, true);
    if (!lo || !hi) return;
    if ((lo->array() >= hi->array()).any()) {
      in_.problem(node, "workspace", "min must be below max on every axis");
      return;
    }
    if (((*hi - *lo).array() > kMaxWorkspaceSpan).any()) {
      in_.problem(node, "workspace",
                  "must be at most " + std::to_string(static_cast<int>(kMaxWorkspaceSpan)) + " m across on every axis");
      return;
    }
    w.min = *lo;
    w.max = *hi;
  }

  void access(const YAML::Node& root, Access& a) {
    const YAML::Node node = root["access"];
    if (!node) {
      in_.problem(root, "access", "missing (the open side, e.g. {direction: [-1, 0, 0]}, is required)");
      return;
    }
    if (!in_.expect_map(node, "access", {"direction"})) return;
    auto d = in_.vec3(node, "direction", "access", true);
    if (!d) return;
    if (d->stableNorm() < 1e-9) {  // stableNorm: [-1e300, -1e300, 0] must not overflow to inf
      in_.problem(node["direction"], "access.direction", "must not be zero");
      return;
    }
    a.direction = d->stableNormalized();
  }

  void gripper(const YAML::Node& node, GripperSpec& g) {
    if (!in_.expect_map(node, "gripper", {"box", "speed", "force_limit"})) return;
    if (node["box"])
      if (auto b = box(node["box"], "gripper.box", kLengthRange)) g.box = *b;
    if (auto s = in_.in_range(node, "speed", "gripper", kGripperSpeedRange, false)) g.speed = *s;
    if (auto f = in_.in_range(node, "force_limit", "gripper", kForceLimitRange, false)) g.force_limit = *f;
  }

  void objects(const YAML::Node& root, Scene& scene) {
    const YAML::Node list = root["objects"];
    if (!list) {
      in_.problem(root, "objects", "missing (at least one object is required)");
      return;
    }
    if (!in_.expect_sequence(list, "objects")) return;
    if (list.size() == 0) in_.problem(list, "objects", "must hold at least one object");
    for (std::size_t i = 0; i < list.size(); ++i) object(list[i], item("objects", i), scene);
  }

  void object(const YAML::Node& node, const std::string& path, Scene& scene) {
    if (!in_.expect_map(node, path, {"name", "box", "cylinder", "mesh", "mass", "pose", "friction", "fragility"}))
      return;
    SceneObject obj;
    obj.name = in_.text(node, "name", path, true).value_or("");
    check_unique_name(node, path, obj.name);
    obj.mass = in_.in_range(node, "mass", path, kMassRange, true).value_or(0);
    obj.pose = pose(node, path, true);
    obj.friction = friction(node, path);
    obj.fragility = in_.in_range(node, "fragility", path, kFragilityRange, false).value_or(1.0);
    const int kinds = !!node["box"] + !!node["cylinder"] + !!node["mesh"];
    if (kinds != 1) {
      in_.problem(node, path, "needs exactly one shape: box, cylinder or mesh");
      return;
    }
    if (node["box"]) {
      auto b = box(node["box"], join_path(path, "box"), kLengthRange);
      if (!b) return;
      obj.shape = *b;
    } else if (node["cylinder"]) {
      auto c = cylinder(node["cylinder"], join_path(path, "cylinder"));
      if (!c) return;
      obj.shape = *c;
    } else {
      Eigen::Vector3d centroid;
      auto m = mesh(node["mesh"], join_path(path, "mesh"), kLengthRange, centroid);
      if (!m) return;
      obj.pose.position += obj.pose.orientation * centroid;  // the pose placed the file's origin
      obj.shape = std::move(*m);
    }
    object_lines_.push_back(node.Mark().line + 1);
    scene.objects.push_back(std::move(obj));
  }

  void planner(const YAML::Node& node, PlannerDefaults& p) {
    if (!in_.expect_map(node, "planner", {"cost", "weights", "threshold"})) return;
    if (auto name = in_.text(node, "cost", "planner", false)) {
      if (auto kind = parse_cost_kind(*name))
        p.cost = *kind;
      else
        in_.problem(node["cost"], "planner.cost",
                    "unknown cost '" + *name + "' (pose_shift, path_length, swept_volume, weighted_swept_volume)");
    }
    if (auto w = in_.numbers(node, "weights", "planner", 6, false)) {
      for (std::size_t i = 0; i < 6; ++i) {
        if (!((*w)[i] >= kWeightRange.min && (*w)[i] <= kWeightRange.max))
          in_.problem(node["weights"], "planner.weights", "each weight must be in " + describe(kWeightRange));
        p.weights[i] = (*w)[i];
      }
    }
    if (auto t = in_.in_range(node, "threshold", "planner", kThresholdRange, false)) p.threshold = *t;
  }

  // A map of setting names to numbers; which names exist is the simulators' to say.
  void settled_settings(const YAML::Node& node, Scene& scene) {
    if (!node.IsMap()) {
      in_.problem(node, "settled_settings", "must be a map of simulation settings to numbers");
      return;
    }
    if (node.size() > 64) {
      in_.problem(node, "settled_settings", "has " + std::to_string(node.size()) + " entries (at most 64)");
      return;
    }
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      const bool word = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      });
      if (!word) {
        in_.problem(entry.first, "settled_settings", "'" + name + "' is not a setting name (a_word_like_this)");
        continue;
      }
      if (const auto value = in_.number(node, name.c_str(), "settled_settings", true)) {
        if (!std::isfinite(*value))
          in_.problem(entry.second, "settled_settings." + name, "must be a finite number");
        else
          scene.settled_settings.emplace_back(name, *value);
      }
    }
  }

  void drops(const YAML::Node& node, DropSettings& d) {
    if (!in_.expect_map(node, "drops", {"floor", "reference_energy"})) return;
    d.floor = in_.in_range(node, "floor", "drops", kCoordinateRange, false);
    if (auto e = in_.in_range(node, "reference_energy", "drops", kReferenceEnergyRange, false)) d.reference_energy = *e;
  }

  YamlReader in_;
  std::filesystem::path base_dir_;
  MeshFiles meshes_;
  std::set<std::string> names_;
  std::vector<int> object_lines_;
};

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& source, const std::filesystem::path& base_dir,
                  MeshFiles meshes) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SceneError({{source, e.mark.is_null() ? 0 : e.mark.line + 1, "", "not valid YAML: " + e.msg}});
  }
  SceneParser parser(source, base_dir, meshes);
  Scene scene = parser.parse(root);
  if (!parser.reader().ok()) throw SceneError(std::move(parser.reader().problems()));
  scene.source = source;
  std::vector<SceneProblem> geometric = geometric_problems(scene, parser.object_lines());
  if (!geometric.empty()) throw SceneError(std::move(geometric));
  return scene;
}

Scene load_scene(const std::filesystem::path& file, MeshFiles meshes) {
  std::ifstream in(file);
  if (!in || std::filesystem::is_directory(file))
    throw SceneError({{file.string(), 0, "", "cannot be read (missing, or not a readable file)"}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(), file.parent_path(), meshes);
}

}  // namespace sda
