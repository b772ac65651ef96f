#include "coordinator/report/execution_report.h"

#include <cmath>
#include <cstdio>

#include "coordinator/report/report_json.h"

namespace sda {

std::string object_names(const Scene& scene, const std::vector<int>& objects) {
  std::string out;
  for (int o : objects) out += (out.empty() ? "" : ", ") + scene.objects[o].name;
  return out.empty() ? "-" : out;
}

void print_execution(const Scene& scene, const Execution& run, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-4s %-14s %9s %9s %9s %6s  %s\n", "step", "removed", "cost", "excess", "planning",
                "sims", "events; failed attempts");
  out << line;
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const ExecutedStep& s = run.steps[i];
    std::string events;
    for (int o : s.dropped) events += (events.empty() ? "" : " ") + scene.objects[o].name + "(dropped)";
    for (int o : s.fell) events += (events.empty() ? "" : " ") + scene.objects[o].name + "(fell)";
    for (int o : s.tipped) events += (events.empty() ? "" : " ") + scene.objects[o].name + "(tipped)";
    std::string failed;
    for (const auto& a : s.attempts)
      if (a.object != s.removed) failed += (failed.empty() ? "" : " ") + scene.objects[a.object].name;
    std::snprintf(line, sizeof line, "%-4zu %-14s %9.4f %9.4f %8.2fs %6lld  %s%s%s\n", i + 1,
                  s.removed >= 0 ? scene.objects[s.removed].name.c_str() : "(none)", s.cost, s.excess, s.planning_time,
                  static_cast<long long>(s.simulations), events.empty() ? "-" : events.c_str(),
                  failed.empty() ? "" : "; failed: ", failed.c_str());
    out << line;
  }
  std::snprintf(line, sizeof line,
                "%s: excess damage %.4f, %d events (%d dropped), planning %.1f s, %lld simulations (%lld reused)\n",
                run.emptied ? "emptied" : "not emptied", run.excess, run.events, run.drops, run.planning_time,
                static_cast<long long>(run.simulations), static_cast<long long>(run.reused));
  out << line;
  if (run.perceived_truth > 0)
    out << run.perceived_truth << " of " << run.steps.size()
        << " steps decided on the true poses: no noisy perception of the pile came to rest\n";
  if (!run.message.empty()) out << run.message << "; left: " << object_names(scene, run.left) << "\n";
}

std::string execution_json(const Scene& scene, const Execution& run,
                           const std::vector<std::pair<std::string, std::string>>& recorded) {
  using json = nlohmann::ordered_json;
  const auto names = [&](const std::vector<int>& objects) {
    json a = json::array();
    for (int o : objects) a.push_back(scene.objects[o].name);
    return a;
  };
  const auto finite = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json settings = json::object();
  for (const auto& [k, v] : recorded) settings[k] = v;
  json steps = json::array();
  for (const auto& s : run.steps) {
    json attempts = json::array();
    for (const auto& a : s.attempts)
      attempts.push_back({{"object", scene.objects[a.object].name},
                          {"status", std::string(to_string(a.status))},
                          {"message", a.message},
                          {"cost", finite(a.cost)},
                          {"predicted", finite(a.predicted)}});
    steps.push_back({{"removed", s.removed >= 0 ? json(scene.objects[s.removed].name) : json(nullptr)},
                     {"cost", s.cost},
                     {"excess", s.excess},
                     {"dropped", names(s.dropped)},
                     {"fell", names(s.fell)},
                     {"tipped", names(s.tipped)},
                     {"events", s.events},
                     {"attempts", attempts},
                     {"planning_time_s", s.planning_time},
                     {"simulations", s.simulations},
                     {"reused", s.reused},
                     {"perception_redraws", s.perception_redraws},
                     {"perceived_truth", s.perceived_truth}});
  }
  const json report = {{"sdafarm", versions_json()},
                       {"scene", {{"name", scene.name}, {"file", scene.source}, {"objects", scene.objects.size()}}},
                       {"settings", settings},
                       {"steps", steps},
                       {"emptied", run.emptied},
                       {"left", names(run.left)},
                       {"message", run.message},
                       {"excess", run.excess},
                       {"events", run.events},
                       {"drops", run.drops},
                       {"planning_time_s", run.planning_time},
                       {"simulations", run.simulations},
                       {"reused", run.reused},
                       {"wall_time_s", run.wall_time}};
  return report.dump(2);
}

}  // namespace sda
