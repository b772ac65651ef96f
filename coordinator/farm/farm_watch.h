// What `sda farm status` shows of a running farm: every coordinator and its plan, every worker,
// and the message rate of every channel, from what its control plane carries (heartbeats,
// progress, the final plan). Fed decoded messages and the clock; holds no transport.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/farm/control_plane.h"

namespace sda {

struct WatchedCoordinator {
  std::string sender, plan_id, scene, engine;
  std::int64_t simulated = 0, pruned = 0, full_tree = 0, in_flight = 0, refused = 0;
  int workers = 0;
  std::optional<double> best_cost;    // empty while no sequence is complete
  std::optional<double> lower_bound;  // empty until heard; infinity when no finite order exists
  double elapsed = 0;
  std::string finished;   // the plan's status once SDA_PLAN arrived; "" while it runs
  double last_heard = 0;  // [s] on the watch's clock
};

struct WatchedWorker {
  std::string sender, host, engine, plan_id;
  int threads = 0, busy = 0;
  std::int64_t jobs = 0, refused = 0;
  double last_heard = 0;
};

struct WatchedChannel {
  std::int64_t messages = 0, bytes = 0;
};

class FarmWatch {
 public:
  // `farm_id` "": every farm's messages. `start`: the clock when listening began [s].
  FarmWatch(std::string farm_id, double start);

  void heard(const Heartbeat& m, double now);
  void heard(const Progress& m, double now);
  void heard(const PlanSummary& m, double now);
  void counted(const std::string& channel, std::size_t bytes);

  bool empty() const { return coordinators_.empty() && workers_.empty(); }
  // The status as a terminal table, or as JSON (docs/farm.md#watching-a-farm).
  std::string text(double now) const;
  nlohmann::ordered_json json(double now) const;

  const std::map<std::string, WatchedCoordinator>& coordinators() const { return coordinators_; }
  const std::map<std::string, WatchedWorker>& workers() const { return workers_; }
  const std::map<std::string, WatchedChannel>& channels() const { return channels_; }
  // The table of channels alone: what was heard when no farm process could be read.
  std::string channels_text(double now) const;

 private:
  bool ours(const std::string& farm_id) const { return farm_id_.empty() || farm_id == farm_id_; }
  WatchedCoordinator& coordinator_of(const std::string& plan_id);

  std::string farm_id_;
  double start_;
  std::map<std::string, WatchedCoordinator> coordinators_;  // by plan id (by sender while idle)
  std::map<std::string, WatchedWorker> workers_;            // by sender id
  std::map<std::string, WatchedChannel> channels_;
};

}  // namespace sda
