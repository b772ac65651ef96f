#include "coordinator/report/experiment_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "build_info.h"
#include "coordinator/report/report_json.h"
#include "coordinator/report/text_format.h"

namespace sda {
namespace {

double percent(std::int64_t n, std::int64_t of) { return of > 0 ? 100.0 * n / of : 0; }

using RunValue = std::function<double(const ExperimentRun&)>;

std::vector<double> values(const std::vector<const ExperimentRun*>& runs, const RunValue& f) {
  std::vector<double> v;
  for (const auto* r : runs)
    if (const double x = f(*r); std::isfinite(x)) v.push_back(x);
  return v;
}

// First-ranked sequences of a scene's planned runs, by count (most first, then by label).
std::vector<std::pair<std::string, int>> first_ranked_counts(const std::string& scene,
                                                             const std::vector<ExperimentRun>& runs) {
  std::map<std::string, int> counts;
  for (const auto& r : runs)
    if (r.scene == scene && r.planned) ++counts[sequence_label(r.first)];
  std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return sorted;
}

}  // namespace

std::string sequence_label(const std::vector<std::string>& names) {
  std::string label;
  for (const auto& n : names) label += (label.empty() ? "" : "-") + n;
  return label;
}

std::string table1_markdown(const std::vector<std::string>& scenes, const std::vector<ExperimentRun>& runs) {
  std::vector<std::string> columns = scenes;
  columns.push_back("Total");
  std::vector<std::vector<const ExperimentRun*>> groups;
  for (const auto& scene : columns) {
    groups.emplace_back();
    for (const auto& r : runs)
      if (r.planned && (scene == "Total" || r.scene == scene)) groups.back().push_back(&r);
  }
  std::ostringstream out;
  out << "| |";
  for (const auto& c : columns) out << " " << c << " μ | σ |";
  out << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out << "---:|---:|";
  out << "\n";
  auto row = [&](const std::string& name, const RunValue& f, int decimals, const char* suffix, bool with_sd) {
    out << "| " << name << " |";
    for (const auto& g : groups) {
      const MeanSd m = mean_sd(values(g, f));
      out << " " << fixed(m.mean, decimals, suffix) << " | " << (with_sd ? fixed(m.sd, decimals, suffix) : "") << " |";
    }
    out << "\n";
  };
  auto share = [](std::int64_t SearchStatistics::*member) -> RunValue {
    return [member](const ExperimentRun& r) { return percent(r.statistics.*member, r.statistics.full_tree); };
  };
  row(
      "mean first-ranked costs per node", [](const ExperimentRun& r) { return r.first_per_node; }, 3, "", true);
  row(
      "mean second-ranked costs per node", [](const ExperimentRun& r) { return r.second_per_node; }, 3, "", true);
  row(
      "pruned tree nodes",
      [](const ExperimentRun& r) { return percent(r.statistics.pruned(), r.statistics.full_tree); }, 1, "%", false);
  row(" - known subtree", share(&SearchStatistics::known_subtree), 1, "%", true);
  row(" - costs exceed existing sequence", share(&SearchStatistics::bound), 1, "%", true);
  row(" - active object moved", share(&SearchStatistics::active_moved), 1, "%", true);
  row(" - object out of workspace", share(&SearchStatistics::out_of_workspace), 1, "%", true);
  row(" - planning failure", share(&SearchStatistics::planning_failure), 1, "%", true);
  row(" - gripper blocked (ours)", share(&SearchStatistics::gripper_blocked), 1, "%", true);
  row(" - unstable or diverged (ours)", share(&SearchStatistics::other_failure), 1, "%", true);
  row(
      "non-pruned nodes with significant movement",
      [](const ExperimentRun& r) {
        return percent(r.statistics.significant, r.statistics.full_tree - r.statistics.pruned());
      },
      1, "%", true);
  out << "| first-action agreement |";
  for (std::size_t i = 0; i < groups.size(); ++i)
    out << " " << (i + 1 < groups.size() ? fixed(100 * first_action_share(columns[i], runs).second, 0, "%") : "")
        << " | |";
  out << "\n| planned runs |";
  for (const auto& g : groups) out << " " << g.size() << " | |";
  out << "\n";
  return out.str();
}

std::string histogram_svg(const std::string& scene, const std::vector<ExperimentRun>& runs) {
  const auto counts = first_ranked_counts(scene, runs);
  int most = 1;
  for (const auto& c : counts) most = std::max(most, c.second);
  const int bar = 28, gap = 12, left = 44, top = 34, height = 160, label_room = 70;
  const int width = left + static_cast<int>(counts.size()) * (bar + gap) + gap;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << std::max(width, 240) << "\" height=\""
      << top + height + label_room << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg << "<title>First-ranked sequences: " << xml_escape(scene) << "</title>\n";
  svg << "<text x=\"" << left << "\" y=\"16\" font-size=\"13\">" << xml_escape(scene)
      << ": first-ranked sequences</text>\n";
  // Axis and gridlines at every integer count (or every 5 when there are many).
  const int step = most > 15 ? 5 : 1;
  for (int y = 0; y <= most; y += step) {
    const double py = top + height - static_cast<double>(y) / most * height;
    svg << "<line x1=\"" << left << "\" x2=\"" << width << "\" y1=\"" << py << "\" y2=\"" << py
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 6 << "\" y=\"" << py + 4 << "\" text-anchor=\"end\">" << y
        << "</text>\n";
  }
  svg << "<text transform=\"translate(12," << top + height / 2
      << ") rotate(-90)\" text-anchor=\"middle\">Frequency</text>\n";
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double x = left + gap + static_cast<double>(i) * (bar + gap);
    const double h = static_cast<double>(counts[i].second) / most * height;
    svg << "<rect class=\"bar\" x=\"" << x << "\" y=\"" << top + height - h << "\" width=\"" << bar << "\" height=\""
        << h << "\" fill=\"#4477aa\"><title>" << xml_escape(counts[i].first) << ": " << counts[i].second
        << "</title></rect>\n";
    svg << "<text x=\"" << x + bar / 2.0 << "\" y=\"" << top + height - h - 3 << "\" text-anchor=\"middle\">"
        << counts[i].second << "</text>\n";
    svg << "<text transform=\"translate(" << x + bar / 2.0 + 4 << "," << top + height + 6
        << ") rotate(90)\" text-anchor=\"start\">" << xml_escape(counts[i].first) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string runs_csv(const std::vector<ExperimentRun>& runs) {
  std::ostringstream out;
  out << "scene,run,seed,planned,first,first_cost,first_per_node,second,second_cost,second_per_node,full_tree,"
         "simulated,pruned,known_subtree,cost_exceeds,active_moved,out_of_workspace,planning_failure,gripper_blocked,"
         "other_failure,significant,simulations_run,wall_time_s,message\n";
  for (const auto& r : runs) {
    const auto& s = r.statistics;
    out << csv_field(r.scene) << ',' << r.run << ',' << r.seed << ',' << (r.planned ? 1 : 0) << ','
        << csv_field(sequence_label(r.first)) << ',' << csv_number(r.first_cost, 6) << ','
        << csv_number(r.first_per_node, 6) << ',' << csv_field(sequence_label(r.second)) << ','
        << csv_number(r.second_cost, 6) << ',' << csv_number(r.second_per_node, 6) << ',' << s.full_tree << ','
        << s.simulated << ',' << s.pruned() << ',' << s.known_subtree << ',' << s.bound << ',' << s.active_moved << ','
        << s.out_of_workspace << ',' << s.planning_failure << ',' << s.gripper_blocked << ',' << s.other_failure << ','
        << s.significant << ',' << s.simulations_run << ',' << csv_number(r.wall_time, 3) << ',' << csv_field(r.message)
        << '\n';
  }
  return out.str();
}

double modal_share(const std::string& scene, const std::vector<ExperimentRun>& runs) {
  const auto counts = first_ranked_counts(scene, runs);
  int planned = 0;
  for (const auto& c : counts) planned += c.second;
  return planned > 0 ? static_cast<double>(counts.front().second) / planned : 0;
}

std::pair<std::string, double> first_action_share(const std::string& scene, const std::vector<ExperimentRun>& runs) {
  std::map<std::string, int> counts;
  int planned = 0;
  for (const auto& r : runs)
    if (r.scene == scene && r.planned && !r.first.empty()) {
      ++counts[r.first.front()];
      ++planned;
    }
  std::pair<std::string, int> most{"", 0};
  for (const auto& c : counts)
    if (c.second > most.second) most = c;  // ties: the first name in order
  return {most.first, planned > 0 ? static_cast<double>(most.second) / planned : 0};
}

}  // namespace sda

namespace sda {

std::string versions_line() {
  return std::string("sdafarm ") + build_info::kVersion + " (git " + build_info::kGitRevision + "), Simbody " +
         build_info::kSimbodyVersion + ", MuJoCo " + build_info::kMujocoVersion + ", " + build_info::kCompiler + " " +
         build_info::kBuildType;
}

std::string experiment_json(const std::string& command,
                            const std::vector<std::pair<std::string, std::string>>& settings,
                            const std::vector<std::string>& scenes, const std::vector<ExperimentRun>& runs) {
  using json = nlohmann::ordered_json;
  json settings_json = json::object();
  for (const auto& [name, value] : settings) settings_json[name] = value;
  json shares = json::object();
  json first_actions = json::object();
  for (const auto& scene : scenes) {
    shares[scene] = modal_share(scene, runs);
    const auto [object, share] = first_action_share(scene, runs);
    first_actions[scene] = {{"object", object}, {"share", share}};
  }
  json runs_json = json::array();
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  for (const auto& r : runs) {
    runs_json.push_back({{"scene", r.scene},
                         {"run", r.run},
                         {"seed", r.seed},
                         {"planned", r.planned},
                         {"message", r.message},
                         {"first", r.first},
                         {"first_cost", number(r.first_cost)},
                         {"second", r.second},
                         {"second_cost", number(r.second_cost)},
                         {"statistics", statistics_json(r.statistics)},
                         {"wall_time_s", r.wall_time}});
  }
  const json report = {{"sdafarm", versions_json()}, {"command", command},    {"settings", settings_json},
                       {"scenes", scenes},           {"modal_share", shares}, {"first_action_agreement", first_actions},
                       {"runs", runs_json}};
  return report.dump(2) + "\n";
}

}  // namespace sda
