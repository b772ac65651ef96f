// A MuJoCo model and its data for one configuration, optionally with the gripper of one grasp
// plan. Internal to worker/mujoco: MuJoCo stays out of everything else.
#pragma once

#include <memory>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/physics_world.h"
#include "worker/simulation/simulation_settings.h"

struct mjModel_;
struct mjData_;

namespace sda {

class MujocoWorld final : public PhysicsWorld {
 public:
  // `grasp` null: no gripper (settling). Otherwise `active` is the object it grasps.
  MujocoWorld(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
              const GraspPlan* grasp, int active);
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  void step_to(double t) override;
  void set_grasped(bool grasped) override;
  std::vector<Pose> object_poses() const override;
  Pose gripper_pose() const override;
  double gripper_contact_force(bool grasped) const override;
  std::int64_t steps() const override { return steps_; }

 private:
  void check_warnings() const;
  void move_gripper();
  void carry();

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  const GraspPlan* grasp_ = nullptr;
  Pose planned_;                            // the active object's pose in the configuration
  int active_body_ = -1;                    // its body id
  int active_qpos_ = -1, active_dof_ = -1;  // its free joint's addresses in qpos and qvel
  bool grasped_ = false;
  int gripper_body_ = -1;          // the paddle's body id, -1 without a gripper
  std::vector<int> qpos_address_;  // per configuration slot, of its free joint
  std::int64_t steps_ = 0;
};

}  // namespace sda
