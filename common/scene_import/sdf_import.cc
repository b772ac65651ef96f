// SDFormat worlds through libsdformat 12 (Debian 12's): models, nested models, links and their
// collisions, with every pose resolved to the world.
#include <sdf/sdf.hh>

#include <cmath>
#include <iostream>
#include <sstream>

#include "common/scene/drop_cost.h"  // kGravity
#include "common/scene_import/imported_body.h"

namespace sda {
namespace {

// Poses are composed with placed(), not ignition's Pose3d product, which is in Gazebo's reversed
// order: an easy mistake to read past.
Pose pose_of(const ignition::math::Pose3d& p) {
  Pose out;
  out.position = {p.Pos().X(), p.Pos().Y(), p.Pos().Z()};
  out.orientation = Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z()).normalized();
  return out;
}

// A console line without its ANSI colour codes.
std::string without_colours(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\x1b') {
      while (i < line.size() && line[i] != 'm') ++i;
      continue;
    }
    out += line[i];
  }
  return out;
}

SceneProblem where(const sdf::ElementPtr& e, const std::string& fallback_file) {
  SceneProblem at;
  at.file = e && !e->FilePath().empty() ? e->FilePath() : fallback_file;
  at.line = e ? e->LineNumber().value_or(0) : 0;
  at.key = e ? e->XmlPath() : "";
  return at;
}

// The element's child by path ("surface/friction/ode/mu") if the file wrote it, else null:
// libsdformat fills defaults in (μ = 1), which must not pass for the file's word.
sdf::ElementPtr written(sdf::ElementPtr e, const std::vector<std::string>& path) {
  for (const std::string& name : path) {
    if (!e || !e->HasElement(name)) return nullptr;
    e = e->FindElement(name);
  }
  return e;
}

class SdfReader {
 public:
  SdfReader(const std::string& source, SceneAssembly& assembly) : source_(source), assembly_(assembly) {}

  // A model placed at `world` (its frame's pose in the world), inside static ancestors or not.
  void model(const sdf::Model& m, const Pose& world, bool fixed, const std::string& scope) {
    const std::string name = scope.empty() ? m.Name() : scope + "::" + m.Name();
    fixed = fixed || m.Static();
    for (uint64_t i = 0; i < m.LinkCount(); ++i) link(*m.LinkByIndex(i), world, fixed, name, m.LinkCount());
    for (uint64_t i = 0; i < m.ModelCount(); ++i) {
      const sdf::Model& nested = *m.ModelByIndex(i);
      ignition::math::Pose3d in_parent;
      if (!resolved(nested.SemanticPose(), "__model__", in_parent, nested.Element())) continue;
      model(nested, placed(world, pose_of(in_parent)), fixed, name);
    }
    if (!fixed && m.LinkCount() > 1)
      assembly_.problem(where(m.Element(), source_),
                        "has " + std::to_string(m.LinkCount()) + " links: an object is one rigid body");
  }

  std::vector<ImportedBody> bodies;

 private:
  bool resolved(const sdf::SemanticPose& semantic, const std::string& to, ignition::math::Pose3d& pose,
                const sdf::ElementPtr& e) {
    const sdf::Errors errors = semantic.Resolve(pose, to);
    for (const auto& error : errors) assembly_.problem(where(e, source_), "its pose: " + error.Message());
    return errors.empty();
  }

  void link(const sdf::Link& l, const Pose& model_world, bool fixed, const std::string& model, uint64_t links) {
    ignition::math::Pose3d in_model;
    if (!resolved(l.SemanticPose(), "__model__", in_model, l.Element())) return;
    ImportedBody body;
    body.name = links == 1 ? model : model + "::" + l.Name();
    body.at = where(l.Element(), source_);
    body.fixed = fixed;
    if (const auto mass = written(l.Element(), {"inertial", "mass"})) body.mass = l.Inertial().MassMatrix().Mass();
    const Pose link_world = placed(model_world, pose_of(in_model));
    for (uint64_t i = 0; i < l.CollisionCount(); ++i) {
      const sdf::Collision& c = *l.CollisionByIndex(i);
      ignition::math::Pose3d in_link;
      if (!resolved(c.SemanticPose(), l.Name(), in_link, c.Element())) continue;
      ImportedCollision out;
      out.name = c.Name();
      out.at = where(c.Element(), source_);
      out.pose = placed(link_world, pose_of(in_link));
      if (const auto mu = written(c.Element(), {"surface", "friction", "ode", "mu"})) out.friction = mu->Get<double>();
      if (geometry(*c.Geom(), out))
        body.collisions.push_back(std::move(out));
      else
        ++body.refused;
    }
    bodies.push_back(std::move(body));
  }

  bool geometry(const sdf::Geometry& g, ImportedCollision& out) {
    switch (g.Type()) {
      case sdf::GeometryType::BOX: {
        const auto s = g.BoxShape()->Size();
        out.geometry = BoxShape{Eigen::Vector3d(s.X(), s.Y(), s.Z())};
        return true;
      }
      case sdf::GeometryType::CYLINDER:
        out.geometry = CylinderShape{g.CylinderShape()->Radius(), g.CylinderShape()->Length()};
        return true;
      case sdf::GeometryType::PLANE: {
        const auto n = g.PlaneShape()->Normal();
        out.geometry = ImportedPlane{Eigen::Vector3d(n.X(), n.Y(), n.Z())};
        return true;
      }
      case sdf::GeometryType::MESH:
        return mesh(*g.MeshShape(), out);
      case sdf::GeometryType::SPHERE:
        out.geometry = UnmappedGeometry{"sphere"};
        return true;
      case sdf::GeometryType::CAPSULE:
        out.geometry = UnmappedGeometry{"capsule"};
        return true;
      case sdf::GeometryType::ELLIPSOID:
        out.geometry = UnmappedGeometry{"ellipsoid"};
        return true;
      default:
        out.geometry = UnmappedGeometry{"geometry of this kind"};
        return true;
    }
  }

  bool mesh(const sdf::Mesh& m, ImportedCollision& out) {
    const auto s = m.Scale();
    if (std::abs(s.X() - s.Y()) > 1e-9 || std::abs(s.X() - s.Z()) > 1e-9) {
      assembly_.problem(out.at, "mesh scale " + short_number(s.X()) + " " + short_number(s.Y()) + " " +
                                    short_number(s.Z()) + " is not uniform: a scene scales a mesh by one factor");
      return false;
    }
    if (!m.Submesh().empty()) {
      assembly_.problem(out.at, "names submesh '" + m.Submesh() + "': a scene takes a mesh file whole");
      return false;
    }
    std::string uri = m.Uri();
    if (uri.rfind("file://", 0) == 0) uri = uri.substr(7);
    if (uri.find("://") != std::string::npos) {
      assembly_.problem(out.at,
                        "mesh URI '" + m.Uri() + "' is not a file path: give it relative to the SDF file, or absolute");
      return false;
    }
    std::filesystem::path file(uri);
    // Relative to the file that holds the element (an included model's own file).
    if (file.is_relative())
      file = std::filesystem::path(m.FilePath().empty() ? source_ : m.FilePath()).parent_path() / file;
    out.geometry = ImportedMesh{file, s.X()};
    return true;
  }

  std::string source_;
  SceneAssembly& assembly_;
};

}  // namespace

ImportedScene import_sdf(const std::filesystem::path& file, const ImportSettings& settings) {
  SceneAssembly assembly(file.string(), settings);
  // What libsdformat prints (an XML parser's own words among them) is kept for the error, not
  // printed behind the user's back.
  std::ostringstream printed;
  sdf::Console::Instance()->SetQuiet(false);
  sdf::Console::Instance()->GetMsgStream().SetStream(&printed);
  sdf::Root root;
  const sdf::Errors errors = root.Load(file.string());
  sdf::Console::Instance()->GetMsgStream().SetStream(&std::cerr);
  sdf::Console::Instance()->SetQuiet(true);
  if (!errors.empty()) {
    std::vector<SceneProblem> problems;
    std::istringstream lines(printed.str());
    for (std::string line; std::getline(lines, line);)
      if (const std::string text = without_colours(line); text.find("Error") != std::string::npos)
        problems.push_back({file.string(), 0, "", text});
    for (const auto& e : errors)
      problems.push_back(
          {e.FilePath().value_or(file.string()), e.LineNumber().value_or(0), e.XmlPath().value_or(""), e.Message()});
    throw SceneError(problems);
  }
  SdfReader reader(file.string(), assembly);
  std::string name = file.stem().string();
  if (root.WorldCount() > 0) {
    const sdf::World& world = *root.WorldByIndex(0);
    name = world.Name();
    if (root.WorldCount() > 1)
      assembly.note("the file has " + std::to_string(root.WorldCount()) + " worlds: the first, '" + name +
                    "', imported");
    const auto g = world.Gravity();
    if ((Eigen::Vector3d(g.X(), g.Y(), g.Z()) - Eigen::Vector3d(0, 0, -kGravity)).norm() > 1e-3)
      assembly.problem(where(written(world.Element(), {"gravity"}), file.string()),
                       "gravity " + short_number(g.X()) + " " + short_number(g.Y()) + " " + short_number(g.Z()) +
                           ": sdafarm simulates 9.81 m/s² along -z");
    for (uint64_t i = 0; i < world.ModelCount(); ++i) {
      const sdf::Model& m = *world.ModelByIndex(i);
      ignition::math::Pose3d pose;
      const sdf::Errors pe = m.SemanticPose().Resolve(pose, "world");
      for (const auto& e : pe) assembly.problem(where(m.Element(), file.string()), "its pose: " + e.Message());
      if (pe.empty()) reader.model(m, pose_of(pose), false, "");
    }
  } else if (const sdf::Model* m = root.Model()) {
    name = m->Name();
    reader.model(*m, Pose{}, false, "");
  }
  return assembly.assemble(name, reader.bodies);
}

}  // namespace sda
