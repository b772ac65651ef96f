// URDF through urdfdom: links fixed to a root link named "world" are the environment, links on
// floating joints from it are objects; a URDF of one link (a product's own file) is one object.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <mutex>

#include "common/scene_import/imported_body.h"

namespace sda {
namespace {

Pose pose_of(const urdf::Pose& p) {
  Pose out;
  out.position = {p.position.x, p.position.y, p.position.z};
  out.orientation = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized();
  return out;
}

// urdfdom reports what is wrong with a file through console_bridge's log: collect it, so that
// the error names the problem and nothing is printed behind the user's back.
class CollectedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines.push_back(text);
  }
  std::vector<std::string> lines;
};

std::mutex log_mutex;  // console_bridge's handler is process-wide

class UrdfReader {
 public:
  UrdfReader(const std::filesystem::path& file, SceneAssembly& assembly) : file_(file), assembly_(assembly) {}

  // `link` placed at `world`; its parent joint of type `joint`, or none for the root.
  void link(const urdf::Link& l, const Pose& world, bool fixed, bool on_object) {
    ImportedBody body;
    body.name = l.name;
    const std::string path = "link[@name='" + l.name + "']";
    body.at = at(path);
    body.fixed = fixed;
    if (l.inertial) body.mass = l.inertial->mass;
    for (std::size_t i = 0; i < l.collision_array.size(); ++i) {
      const urdf::Collision& c = *l.collision_array[i];
      ImportedCollision out;
      out.name = c.name.empty() ? "collision" + std::to_string(i) : c.name;
      out.at = at(path + "/collision[" + std::to_string(i + 1) + "]");
      out.pose = placed(world, pose_of(c.origin));
      if (c.geometry && geometry(*c.geometry, out))
        body.collisions.push_back(std::move(out));
      else
        ++body.refused;
    }
    // The root named "world" is the frame itself: it has collisions only if the file gives them.
    if (!(l.name == "world" && body.collisions.empty())) bodies.push_back(std::move(body));
    for (const auto& j : l.child_joints) {
      const urdf::LinkConstSharedPtr child = model_->getLink(j->child_link_name);
      if (!child) continue;
      const Pose child_world = placed(world, pose_of(j->parent_to_joint_origin_transform));
      const std::string joint_at = "joint[@name='" + j->name + "']";
      if (j->type == urdf::Joint::FIXED) {
        if (on_object) {
          assembly_.problem(at(joint_at),
                            "fixes link '" + child->name + "' to object '" + l.name + "': an object is one rigid body");
          continue;
        }
        link(*child, child_world, fixed, false);
      } else if (j->type == urdf::Joint::FLOATING && fixed) {
        link(*child, child_world, false, true);
      } else {
        assembly_.problem(at(joint_at), "is a " + kind(j->type) +
                                            " joint: sdafarm's objects are free rigid bodies "
                                            "(floating joints from the environment) and its environment is fixed");
      }
    }
  }

  void read(const urdf::ModelInterface& model) {
    model_ = &model;
    const urdf::LinkConstSharedPtr root = model.getRoot();
    if (!root) return;
    if (root->name == "world") {
      link(*root, Pose{}, true, false);
    } else if (root->child_joints.empty()) {
      link(*root, Pose{}, false, true);  // one free body: a product's description
    } else {
      assembly_.problem(at("link[@name='" + root->name + "']"),
                        "is the root of " + std::to_string(model.links_.size()) +
                            " links: a scene's URDF roots them at a link named 'world' (fixed joints for "
                            "the environment, floating joints for objects)");
    }
  }

  std::vector<ImportedBody> bodies;

 private:
  SceneProblem at(const std::string& path) const { return {file_.string(), 0, "/robot/" + path, ""}; }

  static std::string kind(int type) {
    switch (type) {
      case urdf::Joint::REVOLUTE:
        return "revolute";
      case urdf::Joint::CONTINUOUS:
        return "continuous";
      case urdf::Joint::PRISMATIC:
        return "prismatic";
      case urdf::Joint::PLANAR:
        return "planar";
      case urdf::Joint::FLOATING:
        return "floating (under an object)";
      default:
        return "unknown";
    }
  }

  bool geometry(const urdf::Geometry& g, ImportedCollision& out) {
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        out.geometry = BoxShape{Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z)};
        return true;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        out.geometry = CylinderShape{c.radius, c.length};
        return true;
      }
      case urdf::Geometry::MESH:
        return mesh(static_cast<const urdf::Mesh&>(g), out);
      case urdf::Geometry::SPHERE:
        out.geometry = UnmappedGeometry{"sphere"};
        return true;
      default:
        out.geometry = UnmappedGeometry{"geometry of this kind"};
        return true;
    }
  }

  bool mesh(const urdf::Mesh& m, ImportedCollision& out) {
    const auto& s = m.scale;
    if (std::abs(s.x - s.y) > 1e-9 || std::abs(s.x - s.z) > 1e-9) {
      assembly_.problem(out.at, "mesh scale " + short_number(s.x) + " " + short_number(s.y) + " " + short_number(s.z) +
                                    " is not uniform: a scene scales a mesh by one factor");
      return false;
    }
    std::string name = m.filename;
    if (name.rfind("file://", 0) == 0) name = name.substr(7);
    if (name.find("://") != std::string::npos) {
      assembly_.problem(out.at, "mesh '" + m.filename +
                                    "' is not a file path (a ROS package:// needs ROS to resolve): give it "
                                    "relative to the URDF file, or absolute");
      return false;
    }
    std::filesystem::path file(name);
    if (file.is_relative()) file = file_.parent_path() / file;
    out.geometry = ImportedMesh{file, s.x};
    return true;
  }

  std::filesystem::path file_;
  SceneAssembly& assembly_;
  const urdf::ModelInterface* model_ = nullptr;
};

}  // namespace

ImportedScene import_urdf(const std::filesystem::path& file, const ImportSettings& settings) {
  SceneAssembly assembly(file.string(), settings);
  if (!std::filesystem::is_regular_file(file))
    throw SceneError({{file.string(), 0, "", "cannot be read: no such file"}});
  urdf::ModelInterfaceSharedPtr model;
  CollectedLog log;
  {
    const std::lock_guard<std::mutex> lock(log_mutex);
    console_bridge::useOutputHandler(&log);
    model = urdf::parseURDFFile(file.string());
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    std::vector<SceneProblem> problems;
    for (const std::string& line : log.lines) problems.push_back({file.string(), 0, "", line});
    if (problems.empty()) problems.push_back({file.string(), 0, "", "is not a URDF file urdfdom can read"});
    throw SceneError(problems);
  }
  UrdfReader reader(file, assembly);
  reader.read(*model);
  return assembly.assemble(model->getName(), reader.bodies);
}

ImportedScene import_scene(const std::filesystem::path& file, const ImportSettings& settings) {
  const std::string ext = file.extension().string();
  if (ext == ".sdf" || ext == ".world") return import_sdf(file, settings);
  if (ext == ".urdf") return import_urdf(file, settings);
  throw SceneError({{file.string(), 0, "", "is neither .sdf, .world nor .urdf: name the format by its extension"}});
}

}  // namespace sda
