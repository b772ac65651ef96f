// Every numerical setting of a simulation, with the values measured stable here
// (docs/simulation.md). Outcomes are chaotic in these: fix them per plan and record them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene.h"
#include "common/search/engine_kind.h"

namespace sda {

struct SimulationSettings {
  // Simbody (worker/simbody): integration (CPodes' implicit BDF, error-controlled).
  double accuracy = 1e-3;
  // Left free, the error control grew steps past what the stiff contacts allow and had 28 % of
  // them rejected, shrinking by up to 4× (6-object container: 4,640 attempts for 3,317 steps).
  // Capped at 2.5 ms every step passed the same error test, and 4 steps fill a recording interval.
  double max_step = 2.5e-3;  // [s]
  // > 0: semi-explicit Euler at this fixed step instead, with no error control (MuJoCo's kind of
  // integrator): the stiff point contact is stable at steps its error control refuses.
  double fixed_step = 0;  // [s]
  // CPodes' implicit BDF with Newton iterations: stable at steps the stiff point contact makes
  // explicit integrators refuse (7x faster on a 6-object container). false: SemiExplicitEuler2.
  bool implicit_integrator = true;
  double record_interval = 0.01;  // [s]: 100 Hz pose recording
  // Contact.
  double foundation_stiffness = 3e5;          // elastic foundation [Pa], meshes
  double foundation_thickness = 0.01;         // [m]
  double brick_stiffness = 3e5;               // box corners on planes [N/m]
  double dissipation = 2.0;                   // Hunt–Crossley [s/m]; the brick contact needs ≥ 2
  double dynamic_friction_ratio = 5.0 / 6.0;  // μd = ratio · μs (0.6 → 0.5)
  double transition_velocity = 1e-2;          // friction regularisation [m/s]
  int box_mesh_resolution = 2;                // createBrickMesh resolution for objects
  int can_sides = 18;                         // cans: an 18-gon prism (contact_meshes.h)...
  double can_segment_length = 0.04;           // [m] ...in rings of side faces this long
  double can_rim_ring = 0.8;                  // caps: a fan to this fraction of r, then rim quads
  double environment_face_size = 0.05;        // [m]: environment boxes are meshed this finely
  // Simbody: points of our own instead of Simbody's contact between boxes, cans, planes and
  // environment boxes (worker/simbody/point_contact.h); meshes and the gripper keep Simbody's.
  // Simbody's own (false) tips cans 12° early, topples boxes early off edges and creeps.
  bool point_contact = true;
  double point_spacing = 0.025;      // [m] along box edges and can sides
  int can_rim_points = 24;           // on each rim, and as many lines along the side
  double point_rest_depth = 1e-5;    // [m] springs reach this far out: an object rests there
  double point_damping_ratio = 1.0;  // of the critical damping of an object's bounce
  // While a perception settles: its noise leaves objects millimetres inside each other, which
  // springs that rest at 10 µm throw apart at critical damping (scene 1 at 3 mm / 1°: 2 of 4
  // copies moved 89-259 mm); ten times over-damped, they part gently (4 of 4 rested).
  double point_settle_damping_ratio = 10.0;
  double point_tangential_ratio = 1.0;  // a point's friction spring, as a fraction of its normal one
  // MuJoCo (worker/mujoco): a fixed step and the constraint solver (docs/simulation.md#the-two-engines).
  // Chosen on 24 resting piles (8 scenes, 3 starting poses each, 3 s without a gripper): these
  // never jumped; at a 2 ms step elliptic cones jumped in 1 of 24, with 6 ms contacts in 5 of 24.
  double mujoco_timestep = 0.001;  // [s]
  int mujoco_iterations = 100;     // Newton solver
  double mujoco_tolerance = 1e-8;
  bool mujoco_elliptic_cone = true;         // false: the pyramid inscribed in the cone, which is weaker
                                            // along its diagonals (a carried carton slid off)
  double mujoco_impratio = 3;               // friction this much stiffer than the normal: less slip
  double mujoco_contact_timeconst = 0.002;  // [s] contact stiffness (solref); at least 2 steps
  int mujoco_contacts_per_body = 16;        // contact buffer size per body; past it, simulation_failed
  // Gripper trajectories.
  double standoff = 0.03;         // [m] the approach starts this far clear of every object
  double lift = 0.03;             // [m] lifted straight up after the grasp, before extraction
  double exit_margin = 0.05;      // [m] carried this far beyond the workspace before release
  double min_segment_time = 0.3;  // [s] shortest segment, so that short moves stay gentle
  // Grasp candidates (grasp_planner.h).
  double grasp_clearance = 0.005;  // [m] a paddle this clear of everything on its approach is clear
  double shift_clearance = 0.01;   // [m] a shifted paddle's edge clears what lies beside the face by this
  double approach_tilt = 0.5236;   // [rad] (30°) the tilted approaches' angle from the access direction
  int max_grasp_attempts = 4;      // feasible candidates kept; a blocked approach falls back to the next
  // Once the carried object is clear_margin past every other object in its corridor, it moves
  // through free space: a robot goes fast there, and nothing else can be touched.
  double clear_margin = 0.05;     // [m]
  double free_space_speed = 1.0;  // [m/s] peak; a quintic over 0.8 m then peaks at 2 m/s²
  // Tolerances.
  double active_moved_distance = 0.01;  // [m] active object displaced more before the grasp
  double active_moved_angle = 0.087;    // [rad] (5°)
  // The gripper is blocked when the force on it stays past the scene's gripper.force_limit at
  // every sample over this long. The paddle striking an object, or an object striking what it
  // carries, is a spike of one or two 10 ms samples (16 N for a 0.5 kg block met at 0.2 m/s);
  // pushing into a jammed pile keeps rising.
  double blocked_time = 0.02;     // [s]
  double path_clearance = 0.002;  // [m] gripper/carried object may touch the environment by this
  // Stopping.
  double rest_window = 0.2;      // [s] at rest: no body moved more than below over this window
  double rest_distance = 1e-3;   // [m]
  double rest_angle = 0.01;      // [rad]
  double max_settle_time = 3.0;  // [s] after the release (or for settling)
  // Before settling, overlaps deeper than this are pushed apart to it (depenetration.h): noisy
  // perceptions leave neighbours millimetres inside each other, and contact throws them apart.
  // Negative: settle the poses as given.
  double settle_kept_overlap = 0.0005;  // [m]
  double budget_check_interval = 0.1;   // [s] how often the running cost is compared with the budget
  double unstable_distance = 0.05;      // [m] settling that moves an object more than this: unstable_start
  // Calm actions take 250–500 steps per simulated second; an object squeezed between the
  // prescribed gripper and a wall drove it to 120,000 (8 µs steps, 140 s of wall time for 3 s).
  double max_step_rate = 10000;  // [steps/s] more: simulation_failed (stalled integrator)
  // A removal takes 2–6 s of simulated time at the default 0.25 m/s; one whose gripper path
  // lasts longer than this to the release is simulation_failed before it starts (a scene's
  // slowest gripper, 0.02 m/s, covers 1.2 m in it).
  double max_action_time = 60;  // [s]
};

// Every setting `engine` uses, by name with its unit, for reports.
std::vector<std::pair<std::string, double>> settings_table(const SimulationSettings& settings, EngineKind engine);

// Sets the setting of that report name (e.g. "transition_velocity_m_per_s") to `value`, for
// benchmarks that measure other settings; throws std::invalid_argument naming an unknown name
// or a value its type cannot hold.
void set_setting(SimulationSettings& settings, const std::string& name, double value);
// "NAME=VALUE" (a command line's --set) through set_setting(); throws std::invalid_argument
// naming what is wrong, "--set …" first.
void apply_setting(SimulationSettings& settings, const std::string& assignment);

// The defaults with the scene's settled_settings (the settings its poses rest under) set, then
// each of `assignments` ("NAME=VALUE", a command line's --set). Throws std::invalid_argument
// naming the scene file or the flag and the setting.
SimulationSettings settings_for(const Scene& scene, const std::vector<std::string>& assignments = {});

// The settings of `settings` that are not the defaults, by name: what a scene settled under
// them records as its settled_settings.
std::vector<std::pair<std::string, double>> changed_settings(const SimulationSettings& settings);

}  // namespace sda
