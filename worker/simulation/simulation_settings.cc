#include "worker/simulation/simulation_settings.h"

namespace sda {

std::vector<std::pair<std::string, double>> settings_table(const SimulationSettings& s, EngineKind engine) {
  std::vector<std::pair<std::string, double>> table;
  if (engine == EngineKind::mujoco)
    table = {{"mujoco_timestep_s", s.mujoco_timestep},
             {"mujoco_iterations", static_cast<double>(s.mujoco_iterations)},
             {"mujoco_tolerance", s.mujoco_tolerance},
             {"mujoco_elliptic_cone", s.mujoco_elliptic_cone ? 1.0 : 0.0},
             {"mujoco_impratio", s.mujoco_impratio},
             {"mujoco_contact_timeconst_s", s.mujoco_contact_timeconst},
             {"mujoco_contacts_per_body", static_cast<double>(s.mujoco_contacts_per_body)}};
  else
    table = {{"accuracy", s.accuracy},
             {"max_step_s", s.max_step},
             {"record_interval_s", s.record_interval},
             {"foundation_stiffness_pa", s.foundation_stiffness},
             {"foundation_thickness_m", s.foundation_thickness},
             {"brick_stiffness_n_per_m", s.brick_stiffness},
             {"dissipation_s_per_m", s.dissipation},
             {"dynamic_friction_ratio", s.dynamic_friction_ratio},
             {"transition_velocity_m_per_s", s.transition_velocity},
             {"box_mesh_resolution", s.box_mesh_resolution},
             {"can_sides", s.can_sides},
             {"can_segment_length_m", s.can_segment_length},
             {"environment_face_size_m", s.environment_face_size}};
  const std::vector<std::pair<std::string, double>> shared = {
      {"standoff_m", s.standoff},
      {"lift_m", s.lift},
      {"exit_margin_m", s.exit_margin},
      {"min_segment_time_s", s.min_segment_time},
      {"clear_margin_m", s.clear_margin},
      {"free_space_speed_m_per_s", s.free_space_speed},
      {"active_moved_distance_m", s.active_moved_distance},
      {"active_moved_angle_rad", s.active_moved_angle},
      {"blocked_time_s", s.blocked_time},
      {"path_clearance_m", s.path_clearance},
      {"grasp_clearance_m", s.grasp_clearance},
      {"shift_clearance_m", s.shift_clearance},
      {"approach_tilt_rad", s.approach_tilt},
      {"max_grasp_attempts", static_cast<double>(s.max_grasp_attempts)},
      {"rest_window_s", s.rest_window},
      {"rest_distance_m", s.rest_distance},
      {"rest_angle_rad", s.rest_angle},
      {"max_settle_time_s", s.max_settle_time},
      {"budget_check_interval_s", s.budget_check_interval},
      {"unstable_distance_m", s.unstable_distance},
      {"max_step_rate_per_s", s.max_step_rate},
      {"max_action_time_s", s.max_action_time}};
  table.insert(table.end(), shared.begin(), shared.end());
  return table;
}

}  // namespace sda
