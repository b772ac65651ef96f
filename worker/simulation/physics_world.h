// What a physics engine gives the removal and settling loops (engine_simulator.h): one world per
// simulation, built from a configuration and optionally the gripper of one grasp plan. An
// engine's types stay behind its implementation of these two interfaces.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/geometry/pose.h"
#include "common/scene/scene.h"
#include "common/search/engine_kind.h"
#include "common/search/job.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;
  // Integrates to time t [s]: exactly there, or at the first fixed step at or past it. Throws
  // std::runtime_error when the engine gives up.
  virtual void step_to(double t) = 0;
  // Grasp (the active object moves with the gripper from now on) or release.
  virtual void set_grasped(bool grasped) = 0;
  // Poses of the configuration's objects, in its order, and of the gripper, now.
  virtual std::vector<Pose> object_poses() const = 0;
  virtual Pose gripper_pose() const = 0;
  // Magnitude of the net contact force on the gripper [N]: on its paddle, and while grasped on
  // the carried object too, as a wrist force sensor would feel it. 0 without a gripper.
  virtual double gripper_contact_force(bool grasped) const = 0;
  virtual std::int64_t steps() const = 0;  // integrator steps so far
};

class PhysicsEngine {
 public:
  virtual ~PhysicsEngine() = default;
  virtual EngineKind kind() const = 0;
  // `grasp` null: no gripper (settling). Otherwise `active` (an index into Scene::objects, in the
  // configuration) is the object it grasps. The world starts at time 0, every object at rest at
  // its configuration pose. Throws std::runtime_error for what the engine cannot model.
  virtual std::unique_ptr<PhysicsWorld> world(const Scene& scene, const Configuration& configuration,
                                              const SimulationSettings& settings, const GraspPlan* grasp,
                                              int active) const = 0;
};

}  // namespace sda
