// Grasp candidates for the active object and their gripper trajectories (paper Alg. 2, T1 and
// T2), checked against the static environment. Pure geometry: no simulation.
//
// Candidates, in this order:
//   1. "access": from the scene's open side, onto the object face that looks most that way;
//   2. "top": from above, onto the face that looks most upwards.
// Each: T1 approaches in a straight line from clear of every object (settings.standoff beyond
// the farthest one along the approach) to touching the face, the paddle's thin side along the
// approach; the grasp holds it (its motion follows the gripper); T2 lifts by settings.lift, then extracts along the
// access direction at the gripper's speed until the object is settings.clear_margin past every other object in its
// corridor, then at settings.free_space_speed until it is settings.exit_margin beyond the workspace; then release. A
// candidate whose paddle (on T1 and T2) or carried object (on T2) reaches more than settings.path_clearance into the
// static environment is rejected, with the reason.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "worker/simulation/gripper_path.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

struct GraspPlan {
  std::string name;                       // "access" or "top"
  Eigen::Quaterniond paddle_orientation;  // of the gripper's box (its x along the approach)
  Eigen::Vector3d grasp_position;         // gripper centre at the grasp [m]
  GripperPath path{Eigen::Vector3d::Zero()};
  double grasp_time = 0;    // end of T1 [s]
  double release_time = 0;  // end of T2 [s]
  bool feasible = false;
  std::string rejection;  // why not, when not feasible
};

// All candidates in order, feasible or not. `active` indexes Scene::objects and must be in
// the configuration.
std::vector<GraspPlan> plan_grasps(const Scene& scene, const Configuration& configuration, int active,
                                   const SimulationSettings& settings);

}  // namespace sda
