#include "coordinator/report/plan_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/util/overloaded.h"
#include "coordinator/report/report_json.h"

namespace sda {
namespace {

using json = nlohmann::ordered_json;  // keys in the order written: sdafarm, command, scene, …

// JSON has no infinity: failed steps' costs are null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json pose_json(const Pose& p) {
  const Rpy r = rpy_from_quaternion(p.orientation);
  return {{"xyz", {p.position.x(), p.position.y(), p.position.z()}},
          {"rpy_deg", {rad_to_deg(r[0]), rad_to_deg(r[1]), rad_to_deg(r[2])}}};
}

json costs_json(const Costs& c) {
  return {{"pose_shift", c.pose_shift},
          {"path_length", c.path_length},
          {"swept_volume", c.swept_volume},
          {"weighted_swept_volume", c.weighted_swept_volume}};
}

json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

json mesh_json(const TriangleMesh& m) {
  json vertices = json::array(), triangles = json::array();
  for (const auto& v : m.vertices) vertices.push_back(vector_json(v));
  for (const auto& t : m.triangles) triangles.push_back({t[0], t[1], t[2]});
  return {{"vertices", vertices}, {"triangles", triangles}};
}

// The shape for drawing: box size, cylinder radius and length, or the mesh itself.
json geometry_json(const Shape& shape) {
  return std::visit(Overloaded{[](const BoxShape& b) {
                                 return json{{"box", vector_json(b.size)}};
                               },
                               [](const CylinderShape& c) {
                                 return json{{"cylinder", {{"radius", c.radius}, {"length", c.length}}}};
                               },
                               [](const MeshShape& m) {
                                 return json{{"mesh", mesh_json(m.mesh)}};
                               }},
                    shape);
}

json environment_json(const Scene& scene) {
  json parts = json::array();
  for (const auto& e : scene.environment) {
    json g = std::visit(Overloaded{[](const PlaneShape& p) {
                                     return json{{"plane", {{"normal", vector_json(p.normal)}, {"offset", p.offset}}}};
                                   },
                                   [](const BoxShape& b) {
                                     return json{{"box", vector_json(b.size)}};
                                   },
                                   [](const MeshShape& m) {
                                     return json{{"mesh", mesh_json(m.mesh)}};
                                   }},
                        e.geometry);
    parts.push_back({{"name", e.name}, {"geometry", g}, {"pose", pose_json(e.pose)}});
  }
  return parts;
}

// Poses as flat [x, y, z, qw, qx, qy, qz, …] arrays, rounded to 0.01 mm: 7 numbers a sample.
json flat_poses(const std::vector<Pose>& poses) {
  json flat = json::array();
  auto round5 = [](double v) { return std::round(v * 1e5) / 1e5; };
  for (const auto& p : poses)
    for (double v : {p.position.x(), p.position.y(), p.position.z(), p.orientation.w(), p.orientation.x(),
                     p.orientation.y(), p.orientation.z()})
      flat.push_back(round5(v));
  return flat;
}

json trajectory_json(const Scene& scene, const Outcome& o) {
  json objects = json::object();
  for (const auto& t : o.trajectories) objects[scene.objects[t.object].name] = flat_poses(t.poses);
  return {{"interval", o.record_interval},
          {"grasp_time", o.grasp_time},
          {"release_time", o.release_time},
          {"objects", objects},
          {"gripper", flat_poses(o.gripper_trajectory)}};
}

json step_json(const Scene& scene, const PlanStep& step) {
  json j = {{"object", scene.objects[step.object].name}, {"cost", number(step.cost)}, {"simulated", step.simulated}};
  if (step.last_of_pile) j["last_of_pile"] = true;
  if (!step.simulated) return j;
  const Outcome& o = step.outcome;
  j["status"] = std::string(to_string(o.status));
  j["grasp"] = o.grasp;
  if (!o.attempts.empty()) j["attempts"] = attempts_json(o);
  if (!o.dropped.empty()) j["dropped"] = dropped_json(scene, o);
  if (!o.message.empty()) j["message"] = o.message;
  if (!o.engine_disagreement.empty()) j["engines_disagree"] = o.engine_disagreement;
  j["costs"] = costs_json(o.costs);
  j["simulation"] = {
      {"simulated_time", o.stats.simulated_time}, {"wall_time", o.stats.wall_time}, {"steps", o.stats.steps}};
  if (!o.trajectories.empty()) j["trajectory"] = trajectory_json(scene, o);
  return j;
}

double percent(std::int64_t part, std::int64_t whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }

std::string names(const Scene& scene, const std::vector<int>& order) {
  std::string s;
  for (int i : order) s += (s.empty() ? "" : " → ") + scene.objects[i].name;
  return s;
}

// A simulated step's line: its cost, how it ended, the grasp, and what fell out of the workspace.
std::string simulated_step_line(const Scene& scene, const PlannerSettings& settings, std::size_t number,
                                const PlanStep& s) {
  char line[256];
  std::snprintf(line, sizeof line, "  %zu. %-14s %s %.4f  %s (%s grasp)", number, scene.objects[s.object].name.c_str(),
                std::string(to_string(settings.cost)).c_str(), s.cost, std::string(to_string(s.outcome.status)).c_str(),
                s.outcome.grasp.c_str());
  std::string text = line;
  for (const Drop& d : s.outcome.dropped) {
    std::snprintf(line, sizeof line, "; %s fell out (%.2f m, drop cost %.4f)", scene.objects[d.object].name.c_str(),
                  d.fall_height, d.cost);
    text += line;
  }
  return text + "\n";
}

// The cost per step that costs anything: not the last object's removal, which is free, unless
// the step before took the rest out with it (finite drops) and every step was simulated.
double cost_per_node(const RankedSequence& seq) {
  const auto simulated = std::count_if(seq.steps.begin(), seq.steps.end(),
                                       [](const PlanStep& s) { return s.simulated || s.last_of_pile; });
  return simulated > 0 ? seq.cost / static_cast<double>(simulated) : 0.0;
}

std::size_t dropped_count(const RankedSequence& seq) {
  std::size_t n = 0;
  for (const PlanStep& s : seq.steps) n += s.outcome.dropped.size();
  return n;
}

}  // namespace

void print_sequence(const Scene& scene, const PlannerSettings& settings, const RankedSequence& seq, const char* title,
                    std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, ": cost %.4f (%.4f per node)\n", seq.cost, cost_per_node(seq));
  out << title << " " << names(scene, seq.order) << line;
  for (std::size_t i = 0; i < seq.steps.size(); ++i) {
    const PlanStep& s = seq.steps[i];
    if (s.simulated) {
      out << simulated_step_line(scene, settings, i + 1, s);
      continue;
    }
    if (s.last_of_pile)
      std::snprintf(line, sizeof line, "  %zu. %-14s %s %.4f  last of its pile, the others out of reach\n", i + 1,
                    scene.objects[s.object].name.c_str(), std::string(to_string(settings.cost)).c_str(), s.cost);
    else
      std::snprintf(line, sizeof line, "  %zu. %-14s last object, nothing left to disturb\n", i + 1,
                    scene.objects[s.object].name.c_str());
    out << line;
  }
}

void print_partial(const Scene& scene, const PlannerSettings& settings, const PartialPlan& partial, std::ostream& out) {
  const RankedSequence& taken = partial.taken;
  const std::size_t all = taken.order.size() + dropped_count(taken) + partial.left.size();
  char line[256];
  if (taken.order.empty()) {
    out << "no object can be taken out first; why each cannot:\n";
  } else {
    std::snprintf(line, sizeof line, ": %zu of %zu, cost %.4f\n", taken.order.size(), all, taken.cost);
    out << "the most that can be taken out " << names(scene, taken.order) << line;
    for (std::size_t i = 0; i < taken.steps.size(); ++i)
      out << simulated_step_line(scene, settings, i + 1, taken.steps[i]);
    out << "left, and why each cannot be taken next:\n";
  }
  for (const PartialPlan::Left& l : partial.left)
    out << "  " << scene.objects[l.object].name << "  " << to_string(l.status) << (l.message.empty() ? "" : ": ")
        << l.message << "\n";
}

void print_plan_summary(const Scene& scene, const PlannerSettings& settings, const Plan& plan, std::ostream& out) {
  if (plan.ranked.empty()) {
    out << "no removal order of " << scene.name << " avoids an infinite-cost step\n";
    if (plan.partial) print_partial(scene, settings, *plan.partial, out);
  } else {
    print_sequence(scene, settings, plan.ranked[0], "best sequence", out);
    for (std::size_t r = 1; r < plan.ranked.size(); ++r)
      print_sequence(scene, settings, plan.ranked[r], r == 1 ? "runner-up" : "next", out);
  }
  const SearchStatistics& s = plan.statistics;
  char line[256];
  std::snprintf(line, sizeof line, "search tree: %lld nodes (search %s, cache %s)\n",
                static_cast<long long>(s.full_tree), std::string(to_string(settings.mode)).c_str(),
                settings.use_cache ? "on" : "off");
  out << line;
  if (!plan.piles.empty()) {
    out << "independent piles: " << plan.piles.size() << ", planned apart and merged:";
    for (std::size_t g = 0; g < plan.piles.size(); ++g) {
      out << (g ? " |" : "");
      for (int i : plan.piles[g]) out << " " << scene.objects[i].name;
    }
    out << "\n";
  }
  if (settings.sampling.samples > 1) {
    const auto& k = settings.sampling;
    std::snprintf(
        line, sizeof line, "robust: each node's cost is the %s of %d samples, pose noise %g m, %g°, seed %llu\n",
        k.statistic == SampleStatistic::mean ? "mean" : ("quantile " + std::to_string(k.quantile).substr(0, 4)).c_str(),
        k.samples, k.noise.position, k.noise.rotation * 180 / M_PI, static_cast<unsigned long long>(k.seed));
    out << line;
  }
  auto row = [&](const char* name, std::int64_t n) {
    std::snprintf(line, sizeof line, "  %-34s %8lld %6.1f%%\n", name, static_cast<long long>(n),
                  percent(n, s.full_tree));
    out << line;
  };
  row("root", s.root);
  row("simulated", s.simulated);
  row("pruned", s.pruned());
  row(" - known subtree", s.known_subtree);
  row(" - cost exceeds existing sequence", s.bound);
  row(" - active object moved", s.active_moved);
  row(" - object out of workspace", s.out_of_workspace);
  row(" - planning failure", s.planning_failure);
  if (s.gripper_blocked) row(" - gripper blocked", s.gripper_blocked);
  if (s.other_failure) row(" - unstable or diverged", s.other_failure);
  if (s.unexplored) row("not reached (search stopped)", s.unexplored);
  if (s.by_piles) row("interleavings of independent piles", s.by_piles);
  if (s.beyond_horizon) row("beyond the lookahead depth, priced at the bound", s.beyond_horizon);
  std::snprintf(line, sizeof line, "  kept nodes with %s > %g: %lld (%.1f%%)\n",
                std::string(to_string(settings.cost)).c_str(), settings.threshold,
                static_cast<long long>(s.significant), percent(s.significant, s.full_tree));
  out << line;
  std::snprintf(line, sizeof line, "simulations run %lld, of which unnecessary %lld; %s %.1f s",
                static_cast<long long>(s.simulations_run), static_cast<long long>(s.simulations_unnecessary),
                plan.virtual_farm ? "virtual time" : "wall time", plan.wall_time);
  out << line;
  if (plan.time_to_first_sequence >= 0) {
    std::snprintf(line, sizeof line, " (first sequence after %.1f s)", plan.time_to_first_sequence);
    out << line;
  }
  out << "\n";
  if (const auto& farm = plan.virtual_farm) {
    const double used = static_cast<double>(s.simulations_run - s.simulations_unnecessary);
    std::snprintf(line, sizeof line,
                  "virtual farm: %d workers, %.1f virtual s in %.1f real s, lanes %.2f busy and %.2f useful\n",
                  farm->lanes, farm->virtual_time, farm->real_time, farm->busy_fraction(),
                  farm->jobs > 0 ? farm->busy_fraction() * used / static_cast<double>(farm->jobs) : 0.0);
    out << line;
  }
  if (s.fallbacks > 0) {
    std::snprintf(line, sizeof line,
                  "grasp fallbacks: %lld removals tried another grasp after a blocked approach, %lld given up "
                  "(%.1f s of %.1f s simulating)\n",
                  static_cast<long long>(s.fallbacks), static_cast<long long>(s.grasps_given_up), s.given_up_wall_time,
                  s.simulation_wall_time);
    out << line;
  }
  if (s.warm_start_entries > 0)
    out << "warm start: " << s.warm_start_reused << " of " << s.warm_start_entries
        << " preloaded outcomes reused, not simulated again\n";
  if (plan.status == PlanStatus::optimal) {
    out << (plan.ranked.empty() ? "search ended: no finite sequence exists\n"
                                : "search ended: the best sequence is optimal\n");
  } else {
    const double gap = plan.gap();
    std::snprintf(
        line, sizeof line, "search stopped (%s): lower bound %.4f, gap %s\n",
        std::string(to_string(plan.status)).c_str(), plan.lower_bound,
        std::isfinite(gap) ? (std::to_string(100 * gap).substr(0, 6) + " %").c_str() : "unknown (no sequence yet)");
    out << line;
  }
}

std::string plan_report_json(const Scene& scene, const PlannerSettings& settings, const Plan& plan,
                             const ReportContext& context) {
  json objects = json::array();
  for (const auto& o : scene.objects)
    objects.push_back({{"name", o.name},
                       {"shape", describe(o.shape)},
                       {"geometry", geometry_json(o.shape)},
                       {"mass", o.mass},
                       {"pose", pose_json(o.pose)}});
  json tree = json::array();
  for (const auto& n : plan.tree) {
    json path = json::array();
    for (int i : n.path) path.push_back(scene.objects[i].name);
    tree.push_back({{"path", path}, {"outcome", n.outcome}, {"cost", number(n.cost)}});
  }
  json improvements = json::array();  // the anytime curve: when the best got cheaper, and to what
  for (const auto& [seconds, cost] : plan.improvements) improvements.push_back({{"time", seconds}, {"cost", cost}});
  json simulation = json::object();
  for (const auto& [name, value] : context.simulation_settings) simulation[name] = value;
  json ranked = json::array();
  for (std::size_t r = 0; r < plan.ranked.size(); ++r) {
    const RankedSequence& seq = plan.ranked[r];
    json order = json::array(), steps = json::array();
    for (int i : seq.order) order.push_back(scene.objects[i].name);
    for (const auto& st : seq.steps) steps.push_back(step_json(scene, st));
    ranked.push_back({{"rank", r + 1},
                      {"order", order},
                      {"cost", seq.cost},
                      {"mean_cost_per_node", cost_per_node(seq)},
                      {"steps", steps}});
  }
  json partial = nullptr;  // the most that can be taken out, when no order avoids an infinite step
  if (plan.partial) {
    json order = json::array(), steps = json::array(), left = json::array();
    for (int i : plan.partial->taken.order) order.push_back(scene.objects[i].name);
    for (const auto& st : plan.partial->taken.steps) steps.push_back(step_json(scene, st));
    for (const PartialPlan::Left& l : plan.partial->left)
      left.push_back({{"object", scene.objects[l.object].name},
                      {"status", std::string(to_string(l.status))},
                      {"message", l.message}});
    partial = {{"order", order}, {"cost", plan.partial->taken.cost}, {"steps", steps}, {"left", left}};
  }
  const SearchStatistics& s = plan.statistics;
  const json statistics = statistics_json(s);
  json report = {
      // Which format this is and its version: docs/schemas/plan-report.schema.json holds it.
      {"report", {{"format", "sdafarm-plan-report"}, {"version", kPlanReportVersion}}},
      {"sdafarm", versions_json()},
      {"command", context.command},
      {"scene",
       {{"name", scene.name},
        {"source", scene.source},
        {"description", scene.description},
        {"objects", objects},
        {"environment", environment_json(scene)},
        {"workspace", {{"min", vector_json(scene.workspace.min)}, {"max", vector_json(scene.workspace.max)}}},
        {"access", vector_json(scene.access.direction)},
        {"gripper",
         {{"box", vector_json(scene.gripper.box.size)},
          {"speed", scene.gripper.speed},
          {"force_limit", scene.gripper.force_limit}}}}},
      {"settings",
       {{"policy", context.policy},
        {"search", std::string(to_string(settings.mode))},
        {"cost", std::string(to_string(settings.cost))},
        {"weights", settings.weights},
        {"top_k", settings.top_k},
        {"threshold", settings.threshold},
        {"drops", std::string(to_string(settings.drops))},
        {"event_cost", settings.event_cost},
        {"cache", settings.use_cache},
        {"predict_children", settings.predict_children},
        {"similarity_tolerance",
         {{"position_m", settings.tolerance.position}, {"angle_rad", settings.tolerance.angle}}},
        {"sampling",
         {{"samples", settings.sampling.samples},
          {"position_noise_m", settings.sampling.noise.position},
          {"rotation_noise_rad", settings.sampling.noise.rotation},
          {"seed", settings.sampling.seed},
          {"statistic", std::string(to_string(settings.sampling.statistic))},
          {"quantile", settings.sampling.quantile}}},
        {"engine", context.engine ? to_string(*context.engine) : to_string(settings.engine)},
        {"simulators", context.simulators},
        {"simulation", simulation}}},
      {"root",
       {{"status", std::string(to_string(context.settle.status))},
        {"settle_simulated_time", context.settle.stats.simulated_time},
        {"settle_wall_time", context.settle.stats.wall_time}}},
      {"ranked", ranked},
      {"partial", partial},
      {"termination",
       {{"status", std::string(to_string(plan.status))},
        {"lower_bound", std::isfinite(plan.lower_bound) ? json(plan.lower_bound) : json(nullptr)},
        {"gap", std::isfinite(plan.gap()) ? json(plan.gap()) : json(nullptr)},
        {"requested_gap", settings.gap},
        {"time_limit", std::isfinite(settings.time_limit) ? json(settings.time_limit) : json(nullptr)}}},
      {"statistics", statistics},
      {"tree", tree},
      {"tree_nodes_left_out", plan.tree_nodes_left_out},
      {"virtual_farm", plan.virtual_farm ? json{{"workers", plan.virtual_farm->lanes},
                                                {"latency", plan.virtual_farm->latency},
                                                {"job_time", plan.virtual_farm->job_time},
                                                {"virtual_time", plan.virtual_farm->virtual_time},
                                                {"real_time", plan.virtual_farm->real_time},
                                                {"busy_fraction", plan.virtual_farm->busy_fraction()},
                                                {"jobs", plan.virtual_farm->jobs}}
                                         : json(nullptr)},
      {"timings",
       {{"wall_time", plan.wall_time},
        {"time_to_first_sequence",
         plan.time_to_first_sequence >= 0 ? json(plan.time_to_first_sequence) : json(nullptr)},
        {"improvements", improvements}}}};
  if (!plan.piles.empty()) {
    json piles = json::array();
    for (const auto& pile : plan.piles) {
      json pile_names = json::array();
      for (int i : pile) pile_names.push_back(scene.objects[i].name);
      piles.push_back(pile_names);
    }
    report["piles"] = piles;
  }
  if (context.engine == EngineChoice::both) {
    json disagreements = json::array();
    for (const auto& d : context.disagreements) {
      json remaining = json::array();
      for (int i : d.remaining) remaining.push_back(scene.objects[i].name);
      disagreements.push_back(
          {{"remaining", remaining}, {"removing", scene.objects[d.active].name}, {"verdicts", d.verdicts}});
    }
    report["engines"] = {{"simulated", context.both_engine_simulations},
                         {"disagreed", context.engine_disagreements},
                         {"disagreements", disagreements}};
  }
  if (!context.refused.empty()) {
    json refused = json::object();
    for (const auto& [kind, count] : context.refused) refused[kind] = count;
    report["refused"] = refused;
  }
  return report.dump(2);
}

}  // namespace sda
