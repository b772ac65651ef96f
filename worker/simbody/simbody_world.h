// A Simbody system for one configuration, optionally with the gripper of one grasp plan, and
// its integrator. Internal to worker/simbody: Simbody stays out of everything else.
#pragma once

#include <memory>
#include <vector>

#include "Simbody.h"
#include "common/scene/scene.h"
#include "common/search/job.h"
#include "worker/simbody/point_contact.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class SimbodyWorld final : public PhysicsWorld {
 public:
  // `grasp` null: no gripper (settling). Otherwise `active` is the object it grasps.
  SimbodyWorld(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
               const GraspPlan* grasp, int active);

  void step_to(double t) override;
  void set_grasped(bool grasped) override;
  std::vector<Pose> object_poses() const override;
  Pose gripper_pose() const override;
  double gripper_contact_force(bool grasped) const override;
  std::int64_t steps() const override;

 private:
  SimTK::State initial_state();
  void start_integrator(const SimulationSettings& settings);
  void add_environment(const Scene& scene, const SimulationSettings& settings);
  void add_object(const SceneObject& object, const SimulationSettings& settings);
  void add_gripper(const Scene& scene, const GraspPlan& grasp, int active_slot, const SimulationSettings& settings);
  void add_point_contact(const SimulationSettings& settings);

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  SimTK::ContactCliqueId static_clique_;             // ground surfaces and the gripper: never touch
  std::vector<SimTK::ContactCliqueId> box_cliques_;  // box meshes: half-spaces join these
  std::vector<SimTK::ContactCliqueId> object_cliques_;
  // With point contact: every surface that meets through points instead (objects' and
  // environment's); the gripper is not in it and still meets the objects' meshes.
  SimTK::ContactCliqueId point_clique_;
  std::vector<PointContactBody> point_bodies_;   // filled while the bodies are added
  const PointContact* point_contact_ = nullptr;  // owned by the force subsystem
  std::vector<SimTK::MobilizedBody::Free> bodies_;
  std::vector<Pose> start_poses_;
  std::unique_ptr<SimTK::MobilizedBody::Translation> gripper_;
  SimTK::MobilizedBodyIndex active_body_;           // the grasped object's body, when there is a gripper
  std::unique_ptr<SimTK::Motion::Custom> carried_;  // the active object's motion while grasped
  Eigen::Vector3d gripper_start_ = Eigen::Vector3d::Zero();
  std::unique_ptr<SimTK::Integrator> integrator_;
  std::int64_t steps_before_ = 0;  // taken before the integrator's last initialize
};

}  // namespace sda
