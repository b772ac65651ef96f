// A job's world as an MJCF document for MuJoCo 2.2 (which has no model-building API): the
// environment as static geoms, each object a free body with its own inertia, and optionally
// the gripper's paddle as a mocap body that never touches the active object. Plain text:
// no MuJoCo types, so it can be read and tested on its own.
#pragma once

#include <string>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "worker/simulation/grasp_planner.h"
#include "worker/simulation/simulation_settings.h"

namespace sda {

// Body names: "object<i>" for configuration slot i, "gripper" for the paddle's mocap body.
// `grasp` null: no gripper.
// Throws std::invalid_argument for what MuJoCo would simulate wrongly: it collides a mesh as its
// convex hull, so a mesh (object or environment) must be convex.
std::string mjcf_model(const Scene& scene, const Configuration& configuration, const SimulationSettings& settings,
                       const GraspPlan* grasp, int active);

}  // namespace sda
