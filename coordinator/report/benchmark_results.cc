#include "coordinator/report/benchmark_results.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "coordinator/report/bootstrap.h"
#include "coordinator/report/report_json.h"
#include "coordinator/report/text_format.h"

namespace sda {
namespace {

std::vector<const BenchmarkRun*> of_policy(const std::string& policy, const std::vector<BenchmarkRun>& runs) {
  std::vector<const BenchmarkRun*> out;
  for (const auto& r : runs)
    if (r.policy == policy && r.error.empty()) out.push_back(&r);
  return out;
}

const BenchmarkRun* on_pile(const std::vector<const BenchmarkRun*>& runs, int pile) {
  for (const auto* r : runs)
    if (r->pile == pile) return r;
  return nullptr;
}

bool is_heuristic(const std::string& policy) { return !is_search_policy(policy) && policy != "greedy"; }

}  // namespace

bool is_search_policy(const std::string& policy) { return policy.rfind("sda", 0) == 0; }

std::vector<PolicySummary> summarise(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs) {
  std::vector<PolicySummary> out;
  for (const auto& policy : policies) {
    PolicySummary s;
    s.policy = policy;
    const auto mine = of_policy(policy, runs);
    s.piles = static_cast<int>(mine.size());
    std::vector<double> excess;
    double events = 0, drops = 0, clean = 0, emptied = 0, planning = 0, steps = 0;
    double predicted = 0, error = 0, bias = 0, on_truth = 0;
    for (const auto* r : mine) {
      on_truth += r->perceived_truth;
      excess.push_back(r->excess);
      events += r->events;
      drops += r->drops;
      clean += r->emptied && r->drops == 0;
      emptied += r->emptied;
      planning += r->planning_time;
      steps += r->decisions;
      predicted += r->predicted_attempts;
      error += r->prediction_error;
      bias += r->prediction_bias;
    }
    const double n = std::max(1, s.piles);
    s.excess_mean = mean_sd(excess).mean;
    s.excess_median = quantile(excess, 0.5);
    s.excess_q25 = quantile(excess, 0.25);
    s.excess_q75 = quantile(excess, 0.75);
    s.events_per_pile = events / n;
    s.drops_per_pile = drops / n;
    s.emptied_without_drop = clean / n;
    s.emptied = emptied / n;
    s.planning_per_pile = planning / n;
    s.planning_per_step = steps > 0 ? planning / steps : 0;
    s.perceived_truth = steps > 0 ? on_truth / steps : 0;
    if (predicted > 0) s.prediction_error = error / predicted, s.prediction_bias = bias / predicted;
    out.push_back(s);
  }
  return out;
}

std::string benchmark_markdown(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs) {
  const auto summary = summarise(policies, runs);
  std::ostringstream md;
  md << "| policy | piles | excess damage, mean | median [IQR] | drop and tip events per pile | drops per pile "
        "| emptied without a drop | emptied | planning per step | planning per pile | step cost realised − predicted, "
        "mean |x| (mean) | steps decided on the true poses |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& s : summary)
    md << "| " << s.policy << " | " << s.piles << " | " << fixed(s.excess_mean, 3) << " | " << fixed(s.excess_median, 3)
       << " [" << fixed(s.excess_q25, 3) << ", " << fixed(s.excess_q75, 3) << "] | " << fixed(s.events_per_pile, 2)
       << " | " << fixed(s.drops_per_pile, 2) << " | " << fixed(100 * s.emptied_without_drop, 0, " %") << " | "
       << fixed(100 * s.emptied, 0, " %") << " | " << fixed(s.planning_per_step, 2, " s") << " | "
       << fixed(s.planning_per_pile, 1, " s") << " | "
       << (std::isfinite(s.prediction_error) ? fixed(s.prediction_error, 3) + " (" + fixed(s.prediction_bias, 3) + ")"
                                             : std::string("–"))
       << " | " << fixed(100 * s.perceived_truth, 0, " %") << " |\n";
  // The aims: each sda variant against the best rule of thumb, and against greedy; pile by pile too.
  const PolicySummary* greedy = nullptr;
  const PolicySummary* best_heuristic = nullptr;
  for (const auto& s : summary) {
    if (s.policy == "greedy") greedy = &s;
    if (is_heuristic(s.policy) && (!best_heuristic || s.events_per_pile < best_heuristic->events_per_pile))
      best_heuristic = &s;
  }
  bool first = true;
  for (const auto& search : summary) {
    if (!is_search_policy(search.policy)) continue;
    const PolicySummary* sda = &search;
    if (first) md << "\n";
    first = false;
    const auto compare = [&](const PolicySummary& other) {
      const double fewer = other.events_per_pile > 0 ? 1 - sda->events_per_pile / other.events_per_pile : NAN;
      md << "- " << sda->policy << " against " << other.policy << ": " << fixed(sda->events_per_pile, 2) << " against "
         << fixed(other.events_per_pile, 2) << " events per pile ("
         << (fewer >= 0 ? fixed(100 * fewer, 0, " % fewer") : fixed(-100 * fewer, 0, " % more")) << "); ";
      int better = 0, same = 0, worse = 0;
      std::vector<double> events, excess;  // sda − other, pile by pile
      const auto mine = of_policy(sda->policy, runs), theirs = of_policy(other.policy, runs);
      for (const auto* r : mine)
        if (const auto* o = on_pile(theirs, r->pile)) {
          better += r->events < o->events;
          same += r->events == o->events;
          worse += r->events > o->events;
          events.push_back(r->events - o->events);
          excess.push_back(r->excess - o->excess);
        }
      md << "pile by pile, fewer events on " << better << ", as many on " << same << ", more on " << worse;
      // An aim is met only where the interval excludes 0.
      const auto interval = [&](const char* what, const std::vector<double>& diffs) {
        const MeanInterval m = bootstrap_mean(diffs);
        md << what << fixed(m.mean, 2) << " [" << fixed(m.lo, 2) << ", " << fixed(m.hi, 2) << "]";
      };
      md << "; paired differences " << sda->policy << " − " << other.policy
         << " per pile (mean, 95 % bootstrap interval): ";
      interval("events ", events);
      interval(", excess damage ", excess);
      md << "\n";
    };
    if (best_heuristic) compare(*best_heuristic);
    if (greedy) compare(*greedy);
  }
  return md.str();
}

std::string benchmark_summary_csv(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs) {
  std::ostringstream csv;
  csv << "policy,piles,excess_mean,excess_median,excess_q25,excess_q75,events_per_pile,drops_per_pile,"
         "emptied_without_drop,emptied,planning_per_step_s,planning_per_pile_s,perceived_truth\n";
  for (const auto& s : summarise(policies, runs))
    csv << csv_field(s.policy) << "," << s.piles << "," << csv_number(s.excess_mean, 4) << ","
        << csv_number(s.excess_median, 4) << "," << csv_number(s.excess_q25, 4) << "," << csv_number(s.excess_q75, 4)
        << "," << csv_number(s.events_per_pile, 3) << "," << csv_number(s.drops_per_pile, 3) << ","
        << csv_number(s.emptied_without_drop, 3) << "," << csv_number(s.emptied, 3) << ","
        << csv_number(s.planning_per_step, 3) << "," << csv_number(s.planning_per_pile, 2) << ","
        << csv_number(s.perceived_truth, 3) << "\n";
  return csv.str();
}

std::string benchmark_runs_csv(const std::vector<BenchmarkRun>& runs) {
  std::ostringstream csv;
  csv << "pile,scene_file,objects,policy,excess,events,drops,emptied,left,steps,planning_s,simulations,reused,"
         "wall_s,error,predicted_attempts,prediction_error,prediction_bias,perceived_truth\n";
  for (const auto& r : runs)
    csv << r.pile << "," << csv_field(r.scene_file) << "," << r.objects << "," << csv_field(r.policy) << ","
        << csv_number(r.excess, 4) << "," << r.events << "," << r.drops << "," << (r.emptied ? 1 : 0) << "," << r.left
        << "," << r.decisions << "," << csv_number(r.planning_time, 3) << "," << r.simulations << "," << r.reused << ","
        << csv_number(r.wall_time, 2) << "," << csv_field(r.error) << "," << r.predicted_attempts << ","
        << csv_number(r.prediction_error, 4) << "," << csv_number(r.prediction_bias, 4) << "," << r.perceived_truth
        << "\n";
  return csv.str();
}

namespace {

// One CSV line's fields; a quoted field may hold commas and doubled quotes.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

std::vector<BenchmarkRun> benchmark_runs_from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<BenchmarkRun> runs;
  // 19 fields; 18 in files written before the perceptions on the truth were recorded, 15
  // before the predictions were.
  constexpr std::size_t kFields = 19, kFieldsBeforeTruth = 18, kFieldsBefore = 15;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1 || line.empty()) continue;  // the header
    const auto f = csv_fields(line);
    if (f.size() != kFields && f.size() != kFieldsBeforeTruth && f.size() != kFieldsBefore)
      throw std::invalid_argument("runs.csv:" + std::to_string(n) + ": " + std::to_string(f.size()) + " fields, not " +
                                  std::to_string(kFields));
    try {
      BenchmarkRun r;
      r.pile = std::stoi(f[0]);
      r.scene_file = f[1];
      r.objects = std::stoi(f[2]);
      r.policy = f[3];
      r.excess = f[4].empty() ? NAN : std::stod(f[4]);
      r.events = std::stoi(f[5]);
      r.drops = std::stoi(f[6]);
      r.emptied = f[7] == "1";
      r.left = std::stoi(f[8]);
      r.decisions = std::stoi(f[9]);
      r.planning_time = f[10].empty() ? 0 : std::stod(f[10]);
      r.simulations = std::stoll(f[11]);
      r.reused = std::stoll(f[12]);
      r.wall_time = f[13].empty() ? 0 : std::stod(f[13]);
      r.error = f[14];
      if (f.size() >= kFieldsBeforeTruth) {
        r.predicted_attempts = std::stoi(f[15]);
        r.prediction_error = f[16].empty() ? 0 : std::stod(f[16]);
        r.prediction_bias = f[17].empty() ? 0 : std::stod(f[17]);
      }
      if (f.size() == kFields) r.perceived_truth = std::stoi(f[18]);
      runs.push_back(r);
    } catch (const std::logic_error&) {  // stoi and stod: not a number, or out of range
      throw std::invalid_argument("runs.csv:" + std::to_string(n) + ": a field is not a number");
    }
  }
  return runs;
}

std::vector<BenchmarkRun> complete_piles(const std::vector<std::string>& policies,
                                         const std::vector<BenchmarkRun>& runs) {
  std::vector<BenchmarkRun> out;
  for (const auto& r : runs) {
    bool all = true;
    for (const auto& p : policies) {
      bool found = false;
      for (const auto& o : runs) found = found || (o.pile == r.pile && o.policy == p);
      all = all && found;
    }
    if (all) out.push_back(r);
  }
  return out;
}

std::string damage_svg(const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs) {
  const int left = 60, top = 40, height = 260, column = 110, bottom = 60;
  const int width = left + column * static_cast<int>(policies.size()) + 20;
  double most = 1;
  for (const auto& r : runs)
    if (r.error.empty() && std::isfinite(r.excess)) most = std::max(most, r.excess);
  // A square-root axis: most piles cost little and a few cost much; both stay readable.
  const auto y = [&](double v) { return top + height - std::sqrt(std::max(0.0, v) / most) * height; };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << top + height + bottom
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<title>Realised excess damage per pile</title>\n"
      << "<text x=\"" << left
      << "\" y=\"18\" font-size=\"13\">Realised excess damage per pile, Σ (c_w − 1), square-root axis</text>\n";
  for (double tick : {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (tick > most) break;
    svg << "<line x1=\"" << left << "\" x2=\"" << width - 10 << "\" y1=\"" << y(tick) << "\" y2=\"" << y(tick)
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y(tick) + 4 << "\" text-anchor=\"end\">" << tick
        << "</text>\n";
  }
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const double cx = left + column * (i + 0.5);
    std::vector<double> v;
    for (const auto* r : of_policy(policies[i], runs)) v.push_back(r->excess);
    svg << "<text x=\"" << cx << "\" y=\"" << top + height + 18 << "\" text-anchor=\"middle\">"
        << xml_escape(policies[i]) << "</text>\n";
    if (v.empty()) continue;
    const double q1 = quantile(v, 0.25), q2 = quantile(v, 0.5), q3 = quantile(v, 0.75);
    const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    svg << "<line x1=\"" << cx << "\" x2=\"" << cx << "\" y1=\"" << y(lo) << "\" y2=\"" << y(hi)
        << "\" stroke=\"#555\"/>\n<rect class=\"box\" x=\"" << cx - 25 << "\" y=\"" << y(q3)
        << "\" width=\"50\" height=\"" << std::max(1.0, y(q1) - y(q3))
        << "\" fill=\"#c8d8ee\" stroke=\"#4477aa\"><title>" << xml_escape(policies[i]) << ": median " << fixed(q2, 3)
        << ", IQR " << fixed(q1, 3) << "–" << fixed(q3, 3) << "</title></rect>\n"
        << "<line x1=\"" << cx - 25 << "\" x2=\"" << cx + 25 << "\" y1=\"" << y(q2) << "\" y2=\"" << y(q2)
        << "\" stroke=\"#224\" stroke-width=\"2\"/>\n";
    for (std::size_t k = 0; k < v.size(); ++k)  // every pile, spread sideways so that dots do not hide each other
      svg << "<circle cx=\"" << cx + 35 + 6 * ((k * 7) % 5) / 4.0 << "\" cy=\"" << y(v[k])
          << "\" r=\"2\" fill=\"#aa3377\" fill-opacity=\"0.6\"/>\n";
    svg << "<text x=\"" << cx << "\" y=\"" << top + height + 34 << "\" text-anchor=\"middle\" fill=\"#555\">mean "
        << fixed(mean_sd(v).mean, 2) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string benchmark_json(const std::string& command, const std::vector<std::pair<std::string, std::string>>& settings,
                           const std::vector<std::string>& policies, const std::vector<BenchmarkRun>& runs) {
  using json = nlohmann::ordered_json;
  json s = json::object();
  for (const auto& [k, v] : settings) s[k] = v;
  json summary = json::array();
  for (const auto& p : summarise(policies, runs))
    summary.push_back(
        {{"policy", p.policy},
         {"piles", p.piles},
         {"excess_mean", p.excess_mean},
         {"excess_median", p.excess_median},
         {"events_per_pile", p.events_per_pile},
         {"drops_per_pile", p.drops_per_pile},
         {"emptied_without_drop", p.emptied_without_drop},
         {"emptied", p.emptied},
         {"planning_per_step_s", p.planning_per_step},
         {"prediction_error", std::isfinite(p.prediction_error) ? json(p.prediction_error) : json(nullptr)},
         {"prediction_bias", std::isfinite(p.prediction_bias) ? json(p.prediction_bias) : json(nullptr)},
         {"perceived_truth", p.perceived_truth}});
  json all = json::array();
  for (const auto& r : runs)
    all.push_back({{"pile", r.pile},
                   {"scene_file", r.scene_file},
                   {"objects", r.objects},
                   {"policy", r.policy},
                   {"excess", r.excess},
                   {"events", r.events},
                   {"drops", r.drops},
                   {"emptied", r.emptied},
                   {"left", r.left},
                   {"steps", r.decisions},
                   {"planning_s", r.planning_time},
                   {"simulations", r.simulations},
                   {"reused", r.reused},
                   {"wall_s", r.wall_time},
                   {"error", r.error},
                   {"perceived_truth", r.perceived_truth}});
  const json report = {
      {"sdafarm", versions_json()}, {"command", command}, {"settings", s}, {"summary", summary}, {"runs", all}};
  return report.dump(2);
}

}  // namespace sda
