// Grasp candidates for the active object and their gripper trajectories (paper Alg. 2, T1 and
// T2), checked against the static environment. Pure geometry: no simulation.
//
// The candidates a robot would consider (docs/simulation.md#grasp-candidates):
//   - approaches: from the scene's open side ("access"), tilted settings.approach_tilt from it
//     upwards, to the left and to the right, and from above ("top");
//   - the paddle not rolled (its height as near the vertical as the approach allows) and rolled
//     90° about the approach;
//   - on the face that looks most along the approach: its centre, and shifted along each face
//     axis: a paddle wider than the face until it clears what lies beside the face by
//     settings.shift_clearance, a narrower one until flush with an edge.
// Ordered: those whose paddle stays settings.grasp_clearance clear of the environment and of
// every other object on its approach keep the order above (the access centre first); the others
// follow, the clearer first. Checked in that order against the environment until
// settings.max_grasp_attempts are feasible.
//
// Each: T1 approaches in a straight line from clear of every object (settings.standoff beyond the
// farthest one along the approach) to touching the face, the paddle's thin side along the
// approach; the grasp holds it (its motion follows the gripper); T2 lifts by settings.lift, then
// extracts along the access direction at the gripper's speed until the object is
// settings.clear_margin past every other object in its corridor, then at
// settings.free_space_speed until it is settings.exit_margin beyond the workspace; then release.
// A candidate whose paddle (on T1 and T2) or carried object (on T2) reaches more than
// settings.path_clearance into the static environment is rejected, with the reason.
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
  std::string name;                       // "access", "top rolled 90°", "access shifted up 2.7 cm", …
  Eigen::Quaterniond paddle_orientation;  // of the gripper's box (its x along the approach)
  Eigen::Vector3d grasp_position;         // gripper centre at the grasp [m]
  GripperPath path{Eigen::Vector3d::Zero()};
  double grasp_time = 0;    // end of T1 [s]
  double release_time = 0;  // end of T2 [s]
  double clearance = 0;     // [m] least distance of the paddle on its approach to anything (< 0: into it)
  bool feasible = false;
  std::string rejection;  // why not, when not feasible
};

// The candidates checked, in order, feasible or not: at most settings.max_grasp_attempts are
// feasible. `active` indexes Scene::objects and must be in the configuration.
std::vector<GraspPlan> plan_grasps(const Scene& scene, const Configuration& configuration, int active,
                                   const SimulationSettings& settings);

// Why the candidates were rejected, for a planning_failure: each reason with the first candidate
// it rejected and how many more.
std::string rejections(const std::vector<GraspPlan>& grasps);

}  // namespace sda
