// The scene every process shares: static environment, workspace, access side, gripper and the
// objects of the pile. SI units, z up, world frame. Loaded by common/scene/scene_loader.h.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common/costs/cost_kind.h"
#include "common/geometry/pose.h"
#include "common/scene/shape.h"

namespace sda {

// Default Coulomb friction where a scene gives none (cardboard on cardboard or steel).
inline constexpr double kDefaultFriction = 0.6;

struct PlaneShape {                                   // the half-space {x : normal · x ≤ offset} is solid
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing out of the solid
  double offset = 0;                                  // [m]
};

struct EnvironmentPart {
  std::string name;
  std::variant<PlaneShape, BoxShape, MeshShape> geometry;
  Pose pose;  // ignored for planes, which are given in world coordinates
  double friction = kDefaultFriction;
};

struct Workspace {  // an axis-aligned box; an object that leaves it is out_of_workspace
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p, double tolerance = 0) const;
};

struct Access {
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitX();  // unit; the gripper comes from and leaves towards it
};

struct GripperSpec {
  BoxShape box{Eigen::Vector3d(0.04, 0.16, 0.10)};  // the paddle that touches the objects [m]
  double speed = 0.25;                              // cruise speed along its paths [m/s]
  // A robot's arm stops when the contact force on its gripper passes a limit. Above the weight of
  // a 20 kg carton with room for pushing loose objects; a shove into a jammed pile reaches
  // thousands of newtons (docs/simulation.md).
  double force_limit = 250;  // [N]
};

struct SceneObject {
  std::string name;
  Shape shape;
  double mass = 0;  // [kg]
  Pose pose;        // of the shape's centroidal frame
  double friction = kDefaultFriction;
  double fragility = 1;  // ≥ 1: multiplies its drop cost (a fragile product costs more)
};

// What an object that falls out of the workspace costs, with finite drops (docs/costs.md#drops):
// fragility · (max(1, threshold) + m·g·h / reference_energy), h its fall to `floor`.
struct DropSettings {
  std::optional<double> floor;     // [m] the height it falls to; by default the workspace's bottom
  double reference_energy = 9.81;  // [J] the fall energy that costs one more: 1 kg falling 1 m
};

struct PlannerDefaults {
  CostKind cost = CostKind::weighted_swept_volume;
  PoseWeights weights = kPaperPoseWeights;
  double threshold = 2.0;  // paper §V: c_w above it counts as significant movement
};

struct Scene {
  std::string name;
  std::string description;
  std::string source;  // the file it came from, for messages and reports
  // The engine its poses were settled in ("simbody" or "mujoco"; empty: not said): what every
  // command simulates it with unless told otherwise, since a pile at rest in one engine need
  // not be at rest in the other.
  std::string settled_with;
  // The simulation settings (by the names reports give them, e.g. point_contact) its poses are
  // at rest under, where they are not the defaults: what every command simulates it with
  // unless its --set says otherwise. Names are checked where settings are made (worker/).
  std::vector<std::pair<std::string, double>> settled_settings;
  std::vector<EnvironmentPart> environment;
  Workspace workspace;
  Access access;
  GripperSpec gripper;
  std::vector<SceneObject> objects;
  PlannerDefaults planner;
  DropSettings drops;

  // Index of the object with this name, or -1.
  int object_index(const std::string& object_name) const;
};

}  // namespace sda
