// What both importers read before it is a scene: bodies, each with its collisions placed in the
// world and the element it came from, so that a problem names the file's element.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/scene/scene.h"
#include "common/scene/scene_error.h"
#include "common/scene_import/scene_import.h"

namespace sda {

struct ImportedPlane {  // through the collision frame's origin
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};
struct ImportedMesh {
  std::filesystem::path file;  // resolved: absolute, or relative to the working folder
  double scale = 1;
};
struct UnmappedGeometry {
  std::string kind;  // "sphere", "capsule", …
};
using ImportedGeometry = std::variant<BoxShape, CylinderShape, ImportedPlane, ImportedMesh, UnmappedGeometry>;

struct ImportedCollision {
  std::string name;
  SceneProblem at;  // its file, line and element path; message empty
  Pose pose;        // of the geometry's frame, in the world
  ImportedGeometry geometry;
  std::optional<double> friction;  // the file's Coulomb coefficient, where it gives one
};

struct ImportedBody {
  std::string name;  // unique in the file: scoped names for nested models
  SceneProblem at;
  bool fixed = false;  // static: part of the environment
  std::optional<double> mass;
  std::vector<ImportedCollision> collisions;
  int refused = 0;  // collisions already reported as problems
};

// `inner`, given in the frame `outer` places, in the world: how both formats' poses compose.
Pose placed(const Pose& outer, const Pose& inner);

// "0.6", "-1.62": numbers in messages as a reader writes them.
std::string short_number(double value);

// Collects problems and notes while a file is read, and turns its bodies into a scene.
class SceneAssembly {
 public:
  SceneAssembly(std::string source, const ImportSettings& settings) : source_(std::move(source)), settings_(settings) {}

  void problem(const SceneProblem& at, const std::string& message);
  void note(const std::string& text) { notes_.push_back(text); }
  // The scene, or SceneError with every problem found so far and in the bodies.
  ImportedScene assemble(const std::string& name, const std::vector<ImportedBody>& bodies);

 private:
  void add_environment(const ImportedBody& body, Scene& scene);
  void add_object(const ImportedBody& body, Scene& scene);
  std::optional<MeshShape> mesh(const ImportedCollision& c);

  std::string source_;
  ImportSettings settings_;
  std::vector<SceneProblem> problems_;
  std::vector<std::string> notes_;
  int without_friction_ = 0;
};

}  // namespace sda
