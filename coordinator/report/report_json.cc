#include "coordinator/report/report_json.h"

#include <cmath>

#include "build_info.h"

namespace sda {
namespace {

// Infinities and NaN are null in JSON.
nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

}  // namespace

nlohmann::ordered_json versions_json() {
  return {{"version", build_info::kVersion},        {"git_revision", build_info::kGitRevision},
          {"simbody", build_info::kSimbodyVersion}, {"mujoco", build_info::kMujocoVersion},
          {"compiler", build_info::kCompiler},      {"build_type", build_info::kBuildType}};
}

nlohmann::ordered_json statistics_json(const SearchStatistics& s) {
  return {{"full_tree", s.full_tree},
          {"root", s.root},
          {"simulated", s.simulated},
          {"pruned", s.pruned()},
          {"known_subtree", s.known_subtree},
          {"cost_exceeds_existing_sequence", s.bound},
          {"active_object_moved", s.active_moved},
          {"object_out_of_workspace", s.out_of_workspace},
          {"planning_failure", s.planning_failure},
          {"gripper_blocked", s.gripper_blocked},
          {"unstable_or_diverged", s.other_failure},
          {"unexplored", s.unexplored},
          {"by_piles", s.by_piles},
          {"beyond_horizon", s.beyond_horizon},
          {"significant_movement", s.significant},
          {"simulations_run", s.simulations_run},
          {"simulations_unnecessary", s.simulations_unnecessary},
          {"cache_entries", s.cache_entries},
          {"warm_start_entries", s.warm_start_entries},
          {"warm_start_reused", s.warm_start_reused},
          {"fallbacks", s.fallbacks},
          {"grasps_given_up", s.grasps_given_up},
          {"given_up_wall_time", s.given_up_wall_time},
          {"simulation_wall_time", s.simulation_wall_time}};
}

nlohmann::ordered_json attempts_json(const Outcome& o) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const GraspAttempt& a : o.attempts)
    list.push_back({{"grasp", a.grasp},
                    {"status", std::string(to_string(a.status))},
                    {"message", a.message},
                    {"wall_time", a.wall_time}});
  return list;
}

nlohmann::ordered_json dropped_json(const Scene& scene, const Outcome& o) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Drop& d : o.dropped)
    list.push_back({{"object", scene.objects[static_cast<std::size_t>(d.object)].name},
                    {"fall_height", number(d.fall_height)},
                    {"cost", number(d.cost)}});
  return list;
}

nlohmann::ordered_json judged_removal_json(const JudgedRemoval& r) {
  const Outcome& out = r.outcome;
  const Costs& c = out.costs;
  return {{"scene", r.scene},
          {"active", r.active},
          {"status", to_string(out.status)},
          {"grasp", out.grasp},
          {"message", out.message},
          {"cost", to_string(r.cost)},
          {"value", number(out.cost(r.cost))},
          {"threshold", number(r.threshold)},
          {"accepted", r.accepted},
          {"costs",
           {{"pose_shift", number(c.pose_shift)},
            {"path_length", number(c.path_length)},
            {"swept_volume", number(c.swept_volume)},
            {"weighted_swept_volume", number(c.weighted_swept_volume)}}},
          {"stats",
           {{"simulated_time", number(out.stats.simulated_time)},
            {"grasp_time", number(out.grasp_time)},
            {"release_time", number(out.release_time)},
            {"wall_time", number(out.stats.wall_time)},
            {"steps", out.stats.steps},
            {"peak_gripper_force", number(out.stats.peak_gripper_force)},
            {"settle_wall_time", number(r.settle_wall_time)}}},
          {"attempts", attempts_json(out)}};
}

}  // namespace sda
