#include "coordinator/farm/log_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/farm/control_plane.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/message_seal.h"
#include "coordinator/farm/log_events.h"
#include "coordinator/report/report_json.h"

namespace sda {
namespace {

using Event = LoggedMessage;

// The plan id of a message on one of the plan's channels, or "" for other channels.
std::string plan_of(const Event& e) {
  if (e.channel == kPlanChannel) {
    const std::optional<PlanSummary> m = decode_plan_summary(e.data, e.channel);
    return m ? m->header.plan_id : "";
  }
  if (e.channel == kProgressChannel) {
    const std::optional<Progress> m = decode_progress(e.data, e.channel);
    return m ? m->header.plan_id : "";
  }
  return "";
}

bool same_configuration(const Configuration& a, const Configuration& b) {
  if (a.objects != b.objects) return false;
  for (std::size_t i = 0; i < a.poses.size(); ++i)
    if (a.poses[i].position != b.poses[i].position ||
        a.poses[i].orientation.coeffs() != b.poses[i].orientation.coeffs())
      return false;
  return true;
}

// The plan `requested`, or if empty the last plan that finished in the log, else the last one heard of.
std::string choose_plan(const std::vector<Event>& events, const std::string& requested, const std::string& log_file) {
  std::string chosen = requested;
  if (!chosen.empty()) {  // asked for by name: it must be in the log, or the log's plans are named
    std::vector<std::string> plans;
    for (const auto& e : events) {
      const std::string id = plan_of(e);
      if (id.empty() || std::find(plans.begin(), plans.end(), id) != plans.end()) continue;
      if (id == chosen) return chosen;
      plans.push_back(id);
    }
    std::string named;
    for (std::size_t i = 0; i < plans.size() && i < 20; ++i) named += (i ? ", " : "") + plans[i];
    if (plans.size() > 20) named += ", …";
    throw std::runtime_error(log_file + ": no plan '" + chosen + "' in this log" +
                             (plans.empty() ? std::string(" (it holds none)") : "; it holds " + named));
  }
  if (chosen.empty()) {
    std::string last_seen;
    for (const auto& e : events) {
      const std::string id = plan_of(e);
      if (id.empty()) continue;
      last_seen = id;
      if (e.channel == kPlanChannel) chosen = id;
    }
    if (chosen.empty()) chosen = last_seen;
  }
  if (chosen.empty()) {
    // A keyed farm's messages end in a tag: without the key they do not decode as one message.
    bool tagged = false;
    for (const auto& e : events)
      tagged = tagged || (e.channel == kPlanChannel && e.data.size() > MessageSeal::kTailBytes);
    throw std::runtime_error(log_file + ": no plan in this log (no SDA_PROGRESS or SDA_PLAN message" +
                             (tagged ? " that decodes: if the farm ran with a key, give --farm-key)" : ")"));
  }
  return chosen;
}

struct Entry {
  Configuration configuration;
  int active;
  Outcome outcome;
};

// What the log holds of one plan, folded message by message into the Replay and the state below.
class PlanFold {
 public:
  explicit PlanFold(Replay& r) : r_(r) {}

  void add(const Event& e) {
    if (e.channel == kProgressChannel)
      add_progress(e);
    else if (e.channel == kBoundChannel)
      add_bound(e);
    else if (e.channel == kCacheChannel)
      add_cache_entry(e);
    else if (e.channel == kHeartbeatChannel)
      add_heartbeat(e);
    else if (e.channel == kPlanChannel)
      add_summary(e);
  }

  // Per worker: jobs, busy time, heartbeats and utilisation over the plan's span, which ends at
  // the summary or, unfinished, at the log's last event.
  void add_workers(std::int64_t last_event_time) {
    // A log with nothing of the plan but its summary: it started wall_time before that.
    if (start_ < 0 && summary_time_ >= 0) start_ = summary_time_ - static_cast<std::int64_t>(summary_.wall_time * 1e6);
    const std::int64_t end = summary_time_ >= 0 ? summary_time_ : last_event_time;
    for (const auto& b : beats_) {
      if (b.time < start_ || b.time > end) continue;
      auto& w = workers_[b.worker];
      w.id = b.worker;
      w.threads = b.threads;
      ++w.heartbeats;
    }
    // Busy time over the time its threads were there for: the plan's duration.
    const double span = (end - start_) / 1e6;
    for (auto& [id, w] : workers_) {
      if (span > 0) w.utilisation = w.busy_seconds / (std::max(1, w.threads) * span);
      r_.workers.push_back(w);
    }
  }

  bool finished() const { return summary_time_ >= 0; }
  const PlanSummary& summary() const { return summary_; }
  double time_to_summary() const { return (summary_time_ - start_) / 1e6; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  // `m`, decoded, if it is of this plan; empty (counted when it did not decode) otherwise.
  template <typename T>
  std::optional<T> of_plan(std::optional<T> m) {
    if (!m) {
      ++r_.malformed;
      return std::nullopt;
    }
    if (m->header.plan_id != r_.plan_id) return std::nullopt;
    return m;
  }

  // The plan starts where its first progress message says it did, or at its first message.
  void add_progress(const Event& e) {
    const std::optional<Progress> m = of_plan(decode_progress(e.data, e.channel));
    if (!m) return;
    r_.farm_id = m->header.farm_id;
    const std::int64_t began = e.time - static_cast<std::int64_t>(m->elapsed * 1e6);
    if (start_ < 0 || began < start_) start_ = began;
    r_.progress.push_back({m->elapsed, m->simulated, m->pruned, m->in_flight, m->full_tree, m->workers, m->best_cost});
  }

  void add_bound(const Event& e) {
    const std::optional<Bound> m = of_plan(decode_bound(e.data, e.channel));
    if (!m) return;
    if (start_ < 0) start_ = e.time;
    if (m->best && r_.time_to_first_sequence < 0) r_.time_to_first_sequence = (e.time - start_) / 1e6;
  }

  void add_cache_entry(const Event& e) {
    std::optional<CacheEntry> m = of_plan(decode_cache_entry(e.data, e.channel));
    if (!m) return;
    if (start_ < 0) start_ = e.time;
    Entry entry{std::move(m->configuration), m->active, std::move(m->outcome)};
    if (!entry.outcome.worker.empty()) {
      auto& w = workers_[entry.outcome.worker];
      w.id = entry.outcome.worker;
      ++w.jobs;
      w.busy_seconds += entry.outcome.stats.wall_time;
    }
    entries_.push_back(std::move(entry));
  }

  // Workers beat whether or not they have work: those during the plan count, whatever plan they name.
  void add_heartbeat(const Event& e) {
    const std::optional<Heartbeat> m = decode_heartbeat(e.data, e.channel);
    if (!m) {
      ++r_.malformed;
      return;
    }
    if (m->role == SenderRole::worker && m->threads > 0 &&
        m->header.farm_id == (r_.farm_id.empty() ? m->header.farm_id : r_.farm_id))
      beats_.push_back({e.time, m->sender_id, m->threads});
  }

  void add_summary(const Event& e) {
    std::optional<PlanSummary> m = of_plan(decode_plan_summary(e.data, e.channel));
    if (!m) return;
    summary_ = std::move(*m);
    summary_time_ = e.time;
  }

  struct Beat {
    std::int64_t time;
    std::string worker;
    int threads;
  };
  Replay& r_;
  std::int64_t start_ = -1;  // the logger's clock [µs]
  PlanSummary summary_;
  std::int64_t summary_time_ = -1;
  std::vector<Entry> entries_;
  std::map<std::string, ReplayWorker> workers_;
  std::vector<Beat> beats_;
};

// The logged outcome of removing `object` from the configuration `previous` left (the root when
// null, which has `objects` objects), or null. A node stopped at a budget and later run to the
// end was logged twice: the planner used the complete outcome (the other is only a lower bound).
const Entry* logged_step(const std::vector<Entry>& entries, const Entry* previous, int object, std::size_t objects) {
  const Entry* match = nullptr;
  for (const auto& entry : entries) {
    if (entry.active != object) continue;
    if (previous == nullptr ? entry.configuration.objects.size() != objects
                            : !same_configuration(entry.configuration, previous->outcome.child))
      continue;
    if (!match || (match->outcome.status == OutcomeStatus::exceeds_budget &&
                   entry.outcome.status != OutcomeStatus::exceeds_budget))
      match = &entry;
  }
  return match;
}

// Walks the best sequence through the logged outcomes: step i is removed from the child of step
// i − 1. Stops after the first simulated step that is not in the log.
std::vector<ReplayStep> walk_sequence(const PlanSummary& summary, const std::vector<Entry>& entries) {
  std::vector<ReplayStep> steps;
  const Entry* previous = nullptr;
  for (std::size_t i = 0; i < summary.steps.size(); ++i) {
    ReplayStep step;
    step.object_name = summary.steps[i].object_name;
    step.cost = summary.steps[i].cost;
    step.simulated = i + 1 < summary.steps.size();
    if (step.simulated) {
      const Entry* match = logged_step(entries, previous, summary.steps[i].object, summary.steps.size());
      if (match) {
        step.found = true;
        step.outcome = match->outcome;
      }
      previous = match;  // none: a warm-started step, or a lost message; the rest stays unknown
    }
    steps.push_back(std::move(step));
    if (steps.back().simulated && !steps.back().found) break;
  }
  return steps;
}

}  // namespace

Replay replay_log(const std::string& log_file, const std::string& plan_id, const FarmKey* key) {
  Replay r;
  const std::vector<Event> events = read_log(log_file, key, r.unauthenticated);
  r.plan_id = choose_plan(events, plan_id, log_file);
  PlanFold fold(r);
  for (const auto& e : events) fold.add(e);
  r.cache_entries = static_cast<std::int64_t>(fold.entries().size());
  fold.add_workers(events.empty() ? 0 : events.back().time);
  if (!fold.finished()) return r;  // not finished: the timeline so far

  const PlanSummary& summary = fold.summary();
  r.finished = true;
  r.scene = summary.scene_name;
  r.farm_id = summary.header.farm_id;
  r.cost = summary.cost;
  r.status = summary.status ? std::string(to_string(*summary.status)) : "unknown";
  r.lower_bound = summary.lower_bound;
  r.simulated = summary.simulated;
  r.full_tree = summary.full_tree;
  r.wall_time = summary.wall_time;
  r.time_to_proof = fold.time_to_summary();
  r.steps = walk_sequence(summary, fold.entries());
  return r;
}

std::string replay_summary(const Replay& r) {
  std::ostringstream out;
  char line[256];
  out << "plan " << r.plan_id << " of farm " << r.farm_id << (r.scene.empty() ? "" : ", scene " + r.scene) << "\n";
  if (!r.finished) out << "  the log ends before the plan did\n";
  if (r.finished && !r.status.empty() && r.status != "optimal") {
    std::snprintf(line, sizeof line, "  the search stopped (%s) with a proven lower bound of %.4f\n", r.status.c_str(),
                  r.lower_bound.value_or(0));
    out << line;
  }
  if (r.finished) {
    if (!r.cost) {
      out << "  no finite removal order\n";
    } else {
      std::snprintf(line, sizeof line, "  best sequence, cost %.4f:\n", *r.cost);
      out << line;
      for (std::size_t i = 0; i < r.steps.size(); ++i) {
        const auto& s = r.steps[i];
        if (!s.simulated) {
          std::snprintf(line, sizeof line, "    %zu. %-14s last object\n", i + 1, s.object_name.c_str());
        } else if (s.found) {
          std::snprintf(line, sizeof line, "    %zu. %-14s %.4f  %s, %s grasp, simulated by %s in %.2f s\n", i + 1,
                        s.object_name.c_str(), s.cost, std::string(to_string(s.outcome.status)).c_str(),
                        s.outcome.grasp.c_str(), s.outcome.worker.empty() ? "?" : s.outcome.worker.c_str(),
                        s.outcome.stats.wall_time);
        } else {
          std::snprintf(line, sizeof line, "    %zu. %-14s %.4f  (outcome not in the log: warm-started or lost)\n",
                        i + 1, s.object_name.c_str(), s.cost);
        }
        out << line;
      }
    }
  }
  out << "timeline:\n";
  auto seconds = [](double t) {
    return t < 0 ? std::string("-") : std::to_string(t).substr(0, std::to_string(t).find('.') + 3) + " s";
  };
  out << "  first complete sequence after " << seconds(r.time_to_first_sequence) << "\n";
  out << "  optimum proven (search ended) after " << seconds(r.time_to_proof) << "\n";
  std::snprintf(line, sizeof line, "  %lld outcomes logged, %lld nodes simulated of %lld\n",
                static_cast<long long>(r.cache_entries), static_cast<long long>(r.simulated),
                static_cast<long long>(r.full_tree));
  out << line;
  if (r.malformed) out << "  " << r.malformed << " malformed messages skipped\n";
  out << "workers (outcomes the search used; a worker's own count of jobs run may be higher):\n";
  for (const auto& w : r.workers) {
    std::snprintf(line, sizeof line, "  %-32s %2d threads  %4lld used  busy %7.1f s  utilisation %5.1f%%\n",
                  w.id.c_str(), w.threads, static_cast<long long>(w.jobs), w.busy_seconds, 100 * w.utilisation);
    out << line;
  }
  return out.str();
}

std::string replay_report_json(const Replay& r, const std::string& log_file) {
  using json = nlohmann::ordered_json;
  // None, not yet, or infinite: null.
  auto number = [](std::optional<double> v) { return v && std::isfinite(*v) && *v >= 0 ? json(*v) : json(nullptr); };
  json steps = json::array();
  for (const auto& s : r.steps) {
    json j = {{"object", s.object_name}, {"cost", s.cost}, {"simulated", s.simulated}};
    if (s.found) {
      const Outcome& o = s.outcome;
      j["status"] = std::string(to_string(o.status));
      j["grasp"] = o.grasp;
      j["worker"] = o.worker;
      j["costs"] = {{"pose_shift", o.costs.pose_shift},
                    {"path_length", o.costs.path_length},
                    {"swept_volume", o.costs.swept_volume},
                    {"weighted_swept_volume", o.costs.weighted_swept_volume}};
      j["simulation"] = {
          {"simulated_time", o.stats.simulated_time}, {"wall_time", o.stats.wall_time}, {"steps", o.stats.steps}};
    }
    steps.push_back(j);
  }
  json workers = json::array();
  for (const auto& w : r.workers)
    workers.push_back({{"id", w.id},
                       {"threads", w.threads},
                       {"jobs", w.jobs},
                       {"busy_s", w.busy_seconds},
                       {"utilisation", w.utilisation},
                       {"heartbeats", w.heartbeats}});
  json progress = json::array();
  for (const auto& p : r.progress)
    progress.push_back({{"t", p.t},
                        {"simulated", p.simulated},
                        {"pruned", p.pruned},
                        {"in_flight", p.in_flight},
                        {"workers", p.workers},
                        {"best", number(p.best)}});
  json order = json::array();
  for (const auto& s : r.steps) order.push_back(s.object_name);
  const json report = {
      {"sdafarm", versions_json()},
      {"replayed_from", log_file},
      {"farm_id", r.farm_id},
      {"plan_id", r.plan_id},
      {"scene", r.scene},
      {"finished", r.finished},
      {"ranked",
       r.cost ? json::array({{{"rank", 1}, {"order", order}, {"cost", *r.cost}, {"steps", steps}}}) : json::array()},
      {"termination", {{"status", r.status}, {"lower_bound", number(r.lower_bound)}}},
      {"statistics",
       {{"full_tree", r.full_tree},
        {"simulated", r.simulated},
        {"outcomes_logged", r.cache_entries},
        {"malformed_messages", r.malformed}}},
      {"timeline",
       {{"wall_time", r.wall_time},
        {"time_to_first_sequence", number(r.time_to_first_sequence)},
        {"time_to_proof", number(r.time_to_proof)},
        {"workers", workers},
        {"progress", progress}}}};
  return report.dump(2) + "\n";
}

}  // namespace sda
