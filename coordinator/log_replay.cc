#include "coordinator/log_replay.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/lcm_bus.h"
#include "common/wire.h"
#include "coordinator/report_json.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace sda {
namespace {

struct Event {
  std::string channel;
  std::int64_t time;  // the logger's clock [µs]
  std::vector<std::uint8_t> data;
};

std::vector<Event> read_events(const std::string& log_file) {
  lcm::LogFile log(log_file, "r");
  if (!log.good()) throw std::runtime_error(log_file + ": cannot be read as an LCM log");
  std::vector<Event> events;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    const auto* bytes = static_cast<const std::uint8_t*>(e->data);
    events.push_back({e->channel, e->timestamp, std::vector<std::uint8_t>(bytes, bytes + e->datalen)});
  }
  return events;
}

template <typename T>
bool decode_event(const Event& e, T& out) {
  try {
    out = decode<T>(e.data.data(), e.data.size(), e.channel.c_str());
    return true;
  } catch (const WireError&) {
    return false;
  }
}

// The plan id of a message on one of the plan's channels, or "" for other channels.
std::string plan_of(const Event& e) {
  if (e.channel == kPlanChannel) {
    plan_summary_t m;
    return decode_event(e, m) ? m.plan_id : "";
  }
  if (e.channel == kProgressChannel) {
    progress_t m;
    return decode_event(e, m) ? m.plan_id : "";
  }
  return "";
}

bool same_configuration(const Configuration& a, const Configuration& b) {
  if (a.objects != b.objects) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i)
    if (a.poses[i].position != b.poses[i].position || a.poses[i].orientation.coeffs() != b.poses[i].orientation.coeffs())
      return false;
  return true;
}

}  // namespace

Replay replay_log(const std::string& log_file, const std::string& plan_id) {
  const std::vector<Event> events = read_events(log_file);
  Replay r;
  r.plan_id = plan_id;
  if (r.plan_id.empty()) {
    // The last plan that finished, else the last one heard of.
    std::string last_seen;
    for (const auto& e : events) {
      const std::string id = plan_of(e);
      if (id.empty()) continue;
      last_seen = id;
      if (e.channel == kPlanChannel) r.plan_id = id;
    }
    if (r.plan_id.empty()) r.plan_id = last_seen;
  }
  if (r.plan_id.empty()) throw std::runtime_error(log_file + ": no plan in this log (no SDA_PROGRESS or SDA_PLAN message)");

  // The plan starts where its first progress message says it did, or at its first message.
  std::int64_t start = -1;
  plan_summary_t summary;
  std::int64_t summary_time = -1;
  struct Entry {
    Configuration configuration;
    int active;
    Outcome outcome;
  };
  std::vector<Entry> entries;
  std::map<std::string, ReplayWorker> workers;
  struct Beat {
    std::int64_t time;
    std::string worker;
    int threads;
  };
  std::vector<Beat> beats;
  for (const auto& e : events) {
    if (e.channel == kProgressChannel) {
      progress_t m;
      if (!decode_event(e, m)) { ++r.malformed; continue; }
      if (m.plan_id != r.plan_id) continue;
      r.farm_id = m.farm_id;
      const std::int64_t began = e.time - static_cast<std::int64_t>(m.elapsed * 1e6);
      if (start < 0 || began < start) start = began;
      r.progress.push_back({m.elapsed, m.simulated, m.pruned, m.in_flight, m.full_tree, m.workers, m.best_cost});
    } else if (e.channel == kBoundChannel) {
      bound_t m;
      if (!decode_event(e, m)) { ++r.malformed; continue; }
      if (m.plan_id != r.plan_id) continue;
      if (start < 0) start = e.time;
      if (m.best >= 0 && r.time_to_first_sequence < 0) r.time_to_first_sequence = (e.time - start) / 1e6;
    } else if (e.channel == kCacheChannel) {
      cache_entry_t m;
      if (!decode_event(e, m)) { ++r.malformed; continue; }
      if (m.plan_id != r.plan_id) continue;
      if (start < 0) start = e.time;
      try {
        Entry entry{from_wire(m.configuration, "cache entry"), m.active, from_wire(m.outcome)};
        require_active_in(entry.configuration, m.active, "cache entry");
        if (!entry.outcome.worker.empty()) {
          auto& w = workers[entry.outcome.worker];
          w.id = entry.outcome.worker;
          ++w.jobs;
          w.busy_seconds += entry.outcome.stats.wall_time;
        }
        entries.push_back(std::move(entry));
      } catch (const WireError&) {
        ++r.malformed;
      }
    } else if (e.channel == kHeartbeatChannel) {
      heartbeat_t m;
      if (!decode_event(e, m)) { ++r.malformed; continue; }
      // Workers beat whether or not they have work: those during the plan count, whatever plan they name.
      if (m.role == heartbeat_t::ROLE_WORKER && m.threads > 0 && m.farm_id == (r.farm_id.empty() ? m.farm_id : r.farm_id))
        beats.push_back({e.time, m.sender_id, m.threads});
    } else if (e.channel == kPlanChannel) {
      plan_summary_t m;
      if (!decode_event(e, m)) { ++r.malformed; continue; }
      if (m.plan_id != r.plan_id) continue;
      summary = m;
      summary_time = e.time;
    }
  }
  r.cache_entries = static_cast<std::int64_t>(entries.size());
  // A log with nothing of the plan but its summary: it started wall_time before that.
  if (start < 0 && summary_time >= 0) start = summary_time - static_cast<std::int64_t>(summary.wall_time * 1e6);
  const std::int64_t end = summary_time >= 0 ? summary_time : (events.empty() ? 0 : events.back().time);
  for (const auto& b : beats) {
    if (b.time < start || b.time > end) continue;
    auto& w = workers[b.worker];
    w.id = b.worker;
    w.threads = b.threads;
    ++w.heartbeats;
  }
  // Busy time over the time its threads were there for: the plan's duration.
  const double span = (end - start) / 1e6;
  for (auto& [id, w] : workers) {
    if (span > 0) w.utilisation = w.busy_seconds / (std::max(1, w.threads) * span);
    r.workers.push_back(w);
  }
  if (summary_time < 0) return r;  // not finished: the timeline so far

  r.finished = true;
  r.scene = summary.scene_name;
  r.farm_id = summary.farm_id;
  r.cost = summary.cost;
  r.simulated = summary.simulated;
  r.full_tree = summary.full_tree;
  r.wall_time = summary.wall_time;
  r.time_to_proof = (summary_time - start) / 1e6;
  // Walk the best sequence through the logged outcomes: step i is removed from the child of step i − 1.
  const Entry* previous = nullptr;
  for (int i = 0; i < summary.num_steps; ++i) {
    ReplayStep step;
    step.object = summary.order[i];
    step.cost = summary.step_costs[i];
    step.simulated = i + 1 < summary.num_steps;
    const int object = i < static_cast<int>(summary.objects.size()) ? summary.objects[i] : -1;
    if (step.simulated) {
      // A node stopped at a budget and later run to the end was logged twice: the planner used
      // the complete outcome (the other is only a lower bound), so that is the step's.
      const Entry* match = nullptr;
      for (const auto& entry : entries) {
        const bool root = previous == nullptr;
        if (entry.active != object) continue;
        if (root ? entry.configuration.objects.size() != static_cast<std::size_t>(summary.num_steps)
                 : !same_configuration(entry.configuration, previous->outcome.child))
          continue;
        if (!match || (match->outcome.status == OutcomeStatus::exceeds_budget &&
                       entry.outcome.status != OutcomeStatus::exceeds_budget))
          match = &entry;
      }
      if (match) {
        step.found = true;
        step.outcome = match->outcome;
      }
      previous = match;  // none: a warm-started step, or a lost message; the rest stays unknown
    }
    r.steps.push_back(std::move(step));
    if (r.steps.back().simulated && !r.steps.back().found) break;
  }
  return r;
}

std::string replay_summary(const Replay& r) {
  std::ostringstream out;
  char line[256];
  out << "plan " << r.plan_id << " of farm " << r.farm_id << (r.scene.empty() ? "" : ", scene " + r.scene) << "\n";
  if (!r.finished) out << "  the log ends before the plan did\n";
  if (r.finished) {
    if (r.cost < 0) {
      out << "  no finite removal order\n";
    } else {
      std::snprintf(line, sizeof line, "  best sequence, cost %.4f:\n", r.cost);
      out << line;
      for (std::size_t i = 0; i < r.steps.size(); ++i) {
        const auto& s = r.steps[i];
        if (!s.simulated) {
          std::snprintf(line, sizeof line, "    %zu. %-14s last object\n", i + 1, s.object.c_str());
        } else if (s.found) {
          std::snprintf(line, sizeof line, "    %zu. %-14s %.4f  %s, %s grasp, simulated by %s in %.2f s\n", i + 1,
                        s.object.c_str(), s.cost, std::string(to_string(s.outcome.status)).c_str(), s.outcome.grasp.c_str(),
                        s.outcome.worker.empty() ? "?" : s.outcome.worker.c_str(), s.outcome.stats.wall_time);
        } else {
          std::snprintf(line, sizeof line, "    %zu. %-14s %.4f  (outcome not in the log: warm-started or lost)\n",
                        i + 1, s.object.c_str(), s.cost);
        }
        out << line;
      }
    }
  }
  out << "timeline:\n";
  auto seconds = [](double t) { return t < 0 ? std::string("-") : std::to_string(t).substr(0, std::to_string(t).find('.') + 3) + " s"; };
  out << "  first complete sequence after " << seconds(r.time_to_first_sequence) << "\n";
  out << "  optimum proven (search ended) after " << seconds(r.time_to_proof) << "\n";
  std::snprintf(line, sizeof line, "  %lld outcomes logged, %lld nodes simulated of %lld\n",
                static_cast<long long>(r.cache_entries), static_cast<long long>(r.simulated),
                static_cast<long long>(r.full_tree));
  out << line;
  if (r.malformed) out << "  " << r.malformed << " malformed messages skipped\n";
  out << "workers:\n";
  for (const auto& w : r.workers) {
    std::snprintf(line, sizeof line, "  %-32s %2d threads  %4lld jobs  busy %7.1f s  utilisation %5.1f%%\n", w.id.c_str(),
                  w.threads, static_cast<long long>(w.jobs), w.busy_seconds, 100 * w.utilisation);
    out << line;
  }
  return out.str();
}

std::string replay_report_json(const Replay& r, const std::string& log_file) {
  using json = nlohmann::ordered_json;
  auto number = [](double v) { return std::isfinite(v) && v >= 0 ? json(v) : json(nullptr); };
  json steps = json::array();
  for (const auto& s : r.steps) {
    json j = {{"object", s.object}, {"cost", s.cost}, {"simulated", s.simulated}};
    if (s.found) {
      const Outcome& o = s.outcome;
      j["status"] = std::string(to_string(o.status));
      j["grasp"] = o.grasp;
      j["worker"] = o.worker;
      j["costs"] = {{"pose_shift", o.costs.pose_shift},
                    {"path_length", o.costs.path_length},
                    {"swept_volume", o.costs.swept_volume},
                    {"weighted_swept_volume", o.costs.weighted_swept_volume}};
      j["simulation"] = {{"simulated_time", o.stats.simulated_time}, {"wall_time", o.stats.wall_time}, {"steps", o.stats.steps}};
    }
    steps.push_back(j);
  }
  json workers = json::array();
  for (const auto& w : r.workers)
    workers.push_back({{"id", w.id}, {"threads", w.threads}, {"jobs", w.jobs}, {"busy_s", w.busy_seconds},
                       {"utilisation", w.utilisation}, {"heartbeats", w.heartbeats}});
  json progress = json::array();
  for (const auto& p : r.progress)
    progress.push_back({{"t", p.t}, {"simulated", p.simulated}, {"pruned", p.pruned}, {"in_flight", p.in_flight},
                        {"workers", p.workers}, {"best", number(p.best)}});
  json order = json::array();
  for (const auto& s : r.steps) order.push_back(s.object);
  const json report = {
      {"sdafarm", versions_json()},
      {"replayed_from", log_file},
      {"farm_id", r.farm_id},
      {"plan_id", r.plan_id},
      {"scene", r.scene},
      {"finished", r.finished},
      {"ranked", r.cost >= 0 ? json::array({{{"rank", 1}, {"order", order}, {"cost", r.cost}, {"steps", steps}}}) : json::array()},
      {"statistics", {{"full_tree", r.full_tree}, {"simulated", r.simulated}, {"outcomes_logged", r.cache_entries},
                      {"malformed_messages", r.malformed}}},
      {"timeline", {{"wall_time", r.wall_time}, {"time_to_first_sequence", number(r.time_to_first_sequence)},
                    {"time_to_proof", number(r.time_to_proof)}, {"workers", workers}, {"progress", progress}}}};
  return report.dump(2) + "\n";
}

}  // namespace sda
