#include "coordinator/farm/farm_watch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sda {
namespace {

// A farm's messages are bounded by their decoders; what is shown of a stranger's strings is
// bounded here too, so that a hostile sender cannot flood a terminal.
std::string shown(const std::string& s) { return s.substr(0, 64); }

std::string host_of(const std::string& sender) { return shown(sender.substr(0, sender.find(':'))); }

// Plans and workers are few; past these the farm is not one a person reads, or it is hostile.
constexpr std::size_t kMaxCoordinators = 256, kMaxWorkers = 4096, kMaxChannels = 256;

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

// The proven gap, when a sequence and a finite bound are known.
std::optional<double> gap(const WatchedCoordinator& c) {
  if (!c.best_cost || *c.best_cost <= 0 || !c.lower_bound || !std::isfinite(*c.lower_bound)) return std::nullopt;
  return std::max(0.0, (*c.best_cost - *c.lower_bound) / *c.best_cost);
}

}  // namespace

FarmWatch::FarmWatch(std::string farm_id, double start) : farm_id_(std::move(farm_id)), start_(start) {}

WatchedCoordinator& FarmWatch::coordinator_of(const std::string& plan_id) {
  static WatchedCoordinator overflow;  // past the cap: heard, not kept
  auto it = coordinators_.find(plan_id);
  if (it != coordinators_.end()) return it->second;
  if (coordinators_.size() >= kMaxCoordinators) return overflow = {};
  WatchedCoordinator& c = coordinators_[plan_id];
  c.plan_id = shown(plan_id);
  return c;
}

void FarmWatch::heard(const Heartbeat& m, double now) {
  if (!ours(m.header.farm_id)) return;
  if (m.role == SenderRole::coordinator) {
    WatchedCoordinator& c = coordinator_of(m.header.plan_id.empty() ? m.sender_id : m.header.plan_id);
    c.sender = shown(m.sender_id);
    c.engine = shown(m.engine);
    c.in_flight = m.busy;
    c.refused = m.refused;
    c.last_heard = now;
  } else if (m.role == SenderRole::worker) {
    if (!workers_.count(m.sender_id) && workers_.size() >= kMaxWorkers) return;
    WatchedWorker& w = workers_[m.sender_id];
    w.sender = shown(m.sender_id);
    w.host = host_of(m.sender_id);
    w.engine = shown(m.engine);
    w.plan_id = shown(m.header.plan_id);
    w.threads = m.threads;
    w.busy = m.busy;
    w.jobs = m.jobs;
    w.refused = m.refused;
    w.last_heard = now;
  }
}

void FarmWatch::heard(const Progress& m, double now) {
  if (!ours(m.header.farm_id)) return;
  WatchedCoordinator& c = coordinator_of(m.header.plan_id);
  c.scene = shown(m.scene_name);
  c.simulated = m.simulated;
  c.pruned = m.pruned;
  c.full_tree = m.full_tree;
  c.in_flight = m.in_flight;
  c.workers = m.workers;
  c.best_cost = m.best_cost;
  c.lower_bound = m.lower_bound;
  c.elapsed = m.elapsed;
  c.last_heard = now;
}

void FarmWatch::heard(const PlanSummary& m, double now) {
  if (!ours(m.header.farm_id)) return;
  WatchedCoordinator& c = coordinator_of(m.header.plan_id);
  c.scene = shown(m.scene_name);
  c.finished = m.status ? std::string(to_string(*m.status)) : "unknown status";
  c.best_cost = m.cost;
  c.lower_bound = m.lower_bound;
  c.simulated = m.simulated;
  c.full_tree = m.full_tree;
  c.elapsed = m.wall_time;
  c.in_flight = 0;
  c.last_heard = now;
}

void FarmWatch::counted(const std::string& channel, std::size_t bytes) {
  if (!channels_.count(channel) && channels_.size() >= kMaxChannels) return;
  WatchedChannel& c = channels_[shown(channel)];
  ++c.messages;
  c.bytes += static_cast<std::int64_t>(bytes);
}

nlohmann::ordered_json FarmWatch::json(double now) const {
  using json = nlohmann::ordered_json;
  // None yet, or infinite: null.
  const auto number = [](std::optional<double> v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); };
  const double listened = std::max(now - start_, 1e-3);
  json coordinators = json::array(), workers = json::array(), channels = json::object();
  for (const auto& [key, c] : coordinators_)
    coordinators.push_back({{"sender", c.sender},
                            {"plan_id", c.plan_id},
                            {"scene", c.scene},
                            {"engine", c.engine},
                            {"simulated", c.simulated},
                            {"pruned", c.pruned},
                            {"full_tree", c.full_tree},
                            {"in_flight", c.in_flight},
                            {"workers", c.workers},
                            {"best_cost", number(c.best_cost)},
                            {"lower_bound", number(c.lower_bound)},
                            {"gap", number(gap(c))},
                            {"elapsed_s", c.elapsed},
                            {"finished", c.finished},
                            {"refused", c.refused},
                            {"last_heard_s_ago", now - c.last_heard}});
  for (const auto& [key, w] : workers_)
    workers.push_back({{"sender", w.sender},
                       {"host", w.host},
                       {"threads", w.threads},
                       {"busy", w.busy},
                       {"engine", w.engine},
                       {"plan_id", w.plan_id},
                       {"jobs", w.jobs},
                       {"refused", w.refused},
                       {"last_heard_s_ago", now - w.last_heard}});
  for (const auto& [name, c] : channels_)
    channels[name] = {{"messages", c.messages}, {"bytes", c.bytes}, {"per_s", c.messages / listened}};
  return {{"farm_id", farm_id_},
          {"listened_s", listened},
          {"coordinators", coordinators},
          {"workers", workers},
          {"channels", channels}};
}

std::string FarmWatch::text(double now) const {
  const double listened = std::max(now - start_, 1e-3);
  char line[512];
  std::string out = "farm " + (farm_id_.empty() ? std::string("(any)") : farm_id_) + ": " +
                    std::to_string(coordinators_.size()) + " coordinator(s), " + std::to_string(workers_.size()) +
                    " worker(s), listened " + format("%.1f s", listened) + "\n\n";
  std::snprintf(line, sizeof line, "%-28s %-20s %-8s %-36s %-10s %-7s %-9s %s\n", "coordinator plan", "scene", "engine",
                "progress (nodes; jobs at workers)", "best", "gap", "elapsed", "state");
  out += line;
  for (const auto& [key, c] : coordinators_) {
    // Nodes of the search tree (as the report counts them), then jobs at workers now.
    const std::string progress = std::to_string(c.simulated) + " simulated, " + std::to_string(c.pruned) + " pruned, " +
                                 std::to_string(c.in_flight) + " jobs out";
    const std::optional<double> g = gap(c);
    std::snprintf(line, sizeof line, "%-28s %-20s %-8s %-36s %-10s %-7s %-9s %s\n", c.plan_id.substr(0, 28).c_str(),
                  c.scene.substr(0, 20).c_str(), c.engine.c_str(), progress.c_str(),
                  c.best_cost ? format("%.4f", *c.best_cost).c_str() : "-",
                  g ? format("%.1f %%", 100 * *g).c_str() : "-", format("%.1f s", c.elapsed).c_str(),
                  c.finished.empty() ? "planning" : c.finished.c_str());
    out += line;
  }
  std::snprintf(line, sizeof line, "\n%-32s %-16s %7s %5s %-8s %8s %8s %s\n", "worker", "host", "threads", "busy",
                "engine", "jobs run", "refused", "last heard");
  out += line;
  for (const auto& [key, w] : workers_) {
    std::snprintf(line, sizeof line, "%-32s %-16s %7d %5d %-8s %8lld %8lld %.1f s ago\n",
                  w.sender.substr(0, 32).c_str(), w.host.substr(0, 16).c_str(), w.threads, w.busy, w.engine.c_str(),
                  static_cast<long long>(w.jobs), static_cast<long long>(w.refused), now - w.last_heard);
    out += line;
  }
  return out + "\n" + channels_text(now);
}

std::string FarmWatch::channels_text(double now) const {
  const double listened = std::max(now - start_, 1e-3);
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %9s %8s %10s\n", "channel", "messages", "per s", "bytes");
  std::string out = line;
  for (const auto& [name, c] : channels_) {
    std::snprintf(line, sizeof line, "%-20s %9lld %8.1f %10lld\n", name.substr(0, 20).c_str(),
                  static_cast<long long>(c.messages), c.messages / listened, static_cast<long long>(c.bytes));
    out += line;
  }
  return out;
}

}  // namespace sda
