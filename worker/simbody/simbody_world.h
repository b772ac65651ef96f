// A Simbody system for one configuration, optionally with the gripper of one grasp plan.
// Internal to worker/: only worker .cc files include it, so Simbody stays out of everything else.
#pragma once

#include <memory>
#include <vector>

#include "Simbody.h"
#include "common/scene/scene.h"
#include "common/search/job.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class SimbodyWorld {
 public:
  // `grasp` null: no gripper (settling). Otherwise `active` is the object it grasps.
  SimbodyWorld(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
               const GraspPlan* grasp, int active);

  SimTK::MultibodySystem& system() { return system_; }
  // Poses of the configuration's objects, in its order, and of the gripper.
  SimTK::State initial_state();
  std::vector<Pose> object_poses(const SimTK::State& state) const;
  Pose gripper_pose(const SimTK::State& state) const;
  // Grasp (the active object moves with the gripper) or release.
  void set_grasped(SimTK::State& state, bool grasped) const;
  // Magnitude of the net contact force on the gripper [N]: on its paddle, and while grasped on
  // the carried object too, as a wrist force sensor would feel it. 0 without a gripper.
  double gripper_contact_force(const SimTK::State& state, bool grasped) const;

 private:
  void add_environment(const Scene& scene, const SimulationSettings& settings);
  void add_object(const SceneObject& object, const SimulationSettings& settings);
  void add_gripper(const Scene& scene, const GraspPlan& grasp, int active_slot, const SimulationSettings& settings);

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  SimTK::ContactCliqueId static_clique_;             // ground surfaces and the gripper: never touch
  std::vector<SimTK::ContactCliqueId> box_cliques_;  // box meshes: half-spaces join these
  std::vector<SimTK::ContactCliqueId> object_cliques_;
  std::vector<SimTK::MobilizedBody::Free> bodies_;
  std::vector<Pose> start_poses_;
  std::unique_ptr<SimTK::MobilizedBody::Translation> gripper_;
  SimTK::MobilizedBodyIndex active_body_;           // the grasped object's body, when there is a gripper
  std::unique_ptr<SimTK::Motion::Custom> carried_;  // the active object's motion while grasped
  Eigen::Vector3d gripper_start_ = Eigen::Vector3d::Zero();
};

}  // namespace sda
