#include "worker/simulation/simulation_settings.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <variant>

namespace sda {

namespace {

// One setting: its report name, which engine reads it (none: both), and where it lives.
struct Field {
  const char* name;
  std::optional<EngineKind> engine;
  std::variant<double SimulationSettings::*, int SimulationSettings::*, bool SimulationSettings::*> member;
};

const std::vector<Field>& fields() {
  using S = SimulationSettings;
  constexpr auto simbody = EngineKind::simbody;
  constexpr auto mujoco = EngineKind::mujoco;
  static const std::vector<Field> all = {{"mujoco_timestep_s", mujoco, &S::mujoco_timestep},
                                         {"mujoco_iterations", mujoco, &S::mujoco_iterations},
                                         {"mujoco_tolerance", mujoco, &S::mujoco_tolerance},
                                         {"mujoco_elliptic_cone", mujoco, &S::mujoco_elliptic_cone},
                                         {"mujoco_impratio", mujoco, &S::mujoco_impratio},
                                         {"mujoco_contact_timeconst_s", mujoco, &S::mujoco_contact_timeconst},
                                         {"mujoco_contacts_per_body", mujoco, &S::mujoco_contacts_per_body},
                                         {"accuracy", simbody, &S::accuracy},
                                         {"max_step_s", simbody, &S::max_step},
                                         {"fixed_step_s", simbody, &S::fixed_step},
                                         {"implicit_integrator", simbody, &S::implicit_integrator},
                                         {"record_interval_s", simbody, &S::record_interval},
                                         {"foundation_stiffness_pa", simbody, &S::foundation_stiffness},
                                         {"foundation_thickness_m", simbody, &S::foundation_thickness},
                                         {"brick_stiffness_n_per_m", simbody, &S::brick_stiffness},
                                         {"dissipation_s_per_m", simbody, &S::dissipation},
                                         {"dynamic_friction_ratio", simbody, &S::dynamic_friction_ratio},
                                         {"transition_velocity_m_per_s", simbody, &S::transition_velocity},
                                         {"box_mesh_resolution", simbody, &S::box_mesh_resolution},
                                         {"can_sides", simbody, &S::can_sides},
                                         {"can_segment_length_m", simbody, &S::can_segment_length},
                                         {"can_rim_ring", simbody, &S::can_rim_ring},
                                         {"environment_face_size_m", simbody, &S::environment_face_size},
                                         {"point_contact", simbody, &S::point_contact},
                                         {"point_spacing_m", simbody, &S::point_spacing},
                                         {"can_rim_points", simbody, &S::can_rim_points},
                                         {"point_rest_depth_m", simbody, &S::point_rest_depth},
                                         {"point_damping_ratio", simbody, &S::point_damping_ratio},
                                         {"point_settle_damping_ratio", simbody, &S::point_settle_damping_ratio},
                                         {"point_tangential_ratio", simbody, &S::point_tangential_ratio},
                                         {"standoff_m", std::nullopt, &S::standoff},
                                         {"lift_m", std::nullopt, &S::lift},
                                         {"exit_margin_m", std::nullopt, &S::exit_margin},
                                         {"min_segment_time_s", std::nullopt, &S::min_segment_time},
                                         {"clear_margin_m", std::nullopt, &S::clear_margin},
                                         {"free_space_speed_m_per_s", std::nullopt, &S::free_space_speed},
                                         {"active_moved_distance_m", std::nullopt, &S::active_moved_distance},
                                         {"active_moved_angle_rad", std::nullopt, &S::active_moved_angle},
                                         {"blocked_time_s", std::nullopt, &S::blocked_time},
                                         {"path_clearance_m", std::nullopt, &S::path_clearance},
                                         {"grasp_clearance_m", std::nullopt, &S::grasp_clearance},
                                         {"shift_clearance_m", std::nullopt, &S::shift_clearance},
                                         {"approach_tilt_rad", std::nullopt, &S::approach_tilt},
                                         {"max_grasp_attempts", std::nullopt, &S::max_grasp_attempts},
                                         {"rest_window_s", std::nullopt, &S::rest_window},
                                         {"rest_distance_m", std::nullopt, &S::rest_distance},
                                         {"rest_angle_rad", std::nullopt, &S::rest_angle},
                                         {"max_settle_time_s", std::nullopt, &S::max_settle_time},
                                         {"settle_kept_overlap_m", std::nullopt, &S::settle_kept_overlap},
                                         {"budget_check_interval_s", std::nullopt, &S::budget_check_interval},
                                         {"unstable_distance_m", std::nullopt, &S::unstable_distance},
                                         {"max_step_rate_per_s", std::nullopt, &S::max_step_rate},
                                         {"max_action_time_s", std::nullopt, &S::max_action_time}};
  return all;
}

}  // namespace

std::vector<std::pair<std::string, double>> settings_table(const SimulationSettings& s, EngineKind engine) {
  std::vector<std::pair<std::string, double>> table;
  for (const Field& f : fields()) {
    if (f.engine && *f.engine != engine) continue;
    std::visit([&](auto member) { table.emplace_back(f.name, static_cast<double>(s.*member)); }, f.member);
  }
  return table;
}

void set_setting(SimulationSettings& s, const std::string& name, double value) {
  for (const Field& f : fields()) {
    if (name != f.name) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(s.*member)>;
          if (!std::is_same_v<T, double> && (value != std::round(value) || std::abs(value) > 1e9))
            throw std::invalid_argument("setting " + name + " takes a whole number, not " + std::to_string(value));
          if (std::is_same_v<T, bool> && value != 0 && value != 1)
            throw std::invalid_argument("setting " + name + " takes 0 or 1, not " + std::to_string(value));
          s.*member = static_cast<T>(value);
        },
        f.member);
    return;
  }
  throw std::invalid_argument("no simulation setting is named '" + name + "'");
}

void apply_setting(SimulationSettings& settings, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--set " + assignment + ": expected NAME=VALUE");
  std::size_t used = 0;
  const std::string value = assignment.substr(eq + 1);
  double number = 0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw std::invalid_argument("--set " + assignment + ": '" + value + "' is not a number");
  try {
    set_setting(settings, assignment.substr(0, eq), number);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--set " + assignment + ": " + e.what());
  }
}

SimulationSettings settings_for(const Scene& scene, const std::vector<std::string>& assignments) {
  SimulationSettings settings;
  for (const auto& [name, value] : scene.settled_settings) try {
      set_setting(settings, name, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(scene.source + ": settled_settings." + name + ": " + e.what());
    }
  for (const std::string& assignment : assignments) apply_setting(settings, assignment);
  return settings;
}

std::vector<std::pair<std::string, double>> changed_settings(const SimulationSettings& settings) {
  // Both engines' tables: a setting either engine reads.
  std::vector<std::pair<std::string, double>> changed;
  for (EngineKind engine : {EngineKind::simbody, EngineKind::mujoco}) {
    const auto now = settings_table(settings, engine), defaults = settings_table(SimulationSettings{}, engine);
    for (std::size_t i = 0; i < now.size() && i < defaults.size(); ++i)
      if (now[i].second != defaults[i].second &&
          std::none_of(changed.begin(), changed.end(), [&](const auto& c) { return c.first == now[i].first; }))
        changed.push_back(now[i]);
  }
  return changed;
}

}  // namespace sda
