// The coordinator process of the farm: plans over the ZeroMQ work plane and tells the control
// plane (LCM) what it is doing: heartbeats with its work endpoint (about once a second, from a
// thread of its own), the bound on every improvement, every used outcome as a cache entry,
// progress about once a second, and the final plan.
#pragma once

#include <atomic>
#include <string>

#include "common/farm/control_plane.h"
#include "common/farm/scene_bundle.h"
#include "common/farm/zmq_context.h"
#include "coordinator/farm/zmq_dispatcher.h"
#include "coordinator/search/planner.h"

namespace sda {

class LcmBus;  // common/farm/lcm_bus.h: kept out of this header, with the generated LCM types behind it

struct FarmCoordinatorSettings {
  std::string bind = "tcp://*:5555";  // the work endpoint
  std::string advertise;              // the endpoint workers are told; default: bind, with this host's address
  WorkPlaneSettings work;
  double heartbeat_interval = 1.0;  // [s]
};

// What a warm start found in a log.
struct WarmStart {
  int entries = 0;       // outcomes of this scene, preloaded
  int other_scenes = 0;  // entries of other scenes, ignored
  int malformed = 0;
  int unauthenticated = 0;  // with a farm key: entries without its tag
};

class FarmCoordinator {
 public:
  // Every argument is borrowed for the coordinator's lifetime.
  FarmCoordinator(ZmqContext& context, LcmBus& bus, const Scene& scene, const SceneBundle& bundle,
                  const PlannerSettings& planner, FarmCoordinatorSettings settings);
  ~FarmCoordinator();

  // Preloads every SDA_CACHE entry of this scene from an lcm-logger log, so that nothing logged
  // is simulated again. Throws std::runtime_error when the log cannot be read.
  WarmStart warm_start(const std::string& log_file);
  // Plans `root` and publishes the plan.
  Plan plan(const Configuration& root);
  // A plan made of parts (independent piles, each planned alone): searches one part through
  // `through`, a wrapper around work_plane() such as the pile's certificate, with `settings`.
  // Its jobs and bounds are plan "<plan id>/<part>"'s, so that a worker's live budget is never
  // another part's; no cache entry is published (a part's outcomes are of a pile with the others
  // as context), nor the plan: publish_plan does that for the whole.
  Plan plan_part(const Configuration& root, JobDispatcher& through, const PlannerSettings& settings,
                 const std::string& part);
  void publish_plan(const Plan& plan);  // the final plan (SDA_PLAN)
  // One heartbeat (plan() sends them itself, about once a second): for a caller that searches
  // through work_plane() alone, such as sda serve, which keeps its workers between requests.
  void heartbeat(std::int64_t seq, int in_flight);
  double heartbeat_interval() const { return settings_.heartbeat_interval; }
  JobDispatcher& work_plane() { return dispatcher_; }
  const std::string& advertised_endpoint() const { return advertise_; }
  WorkPlaneCounters counters() const { return dispatcher_.counters(); }
  // What the farm refused or dropped, by kind, work plane and control plane: for the report.
  std::vector<std::pair<std::string, std::int64_t>> refusals() const;

 private:
  // One search through `through`; `whole`: of the plan itself (preloaded, cache entries published).
  Plan search(const Configuration& root, JobDispatcher& through, const PlannerSettings& settings, bool whole);
  // The header every control-plane message of a plan has: time, farm, plan, the next sequence number.
  WireHeader next_header();
  void publish_progress(const PlanProgress& p);
  void publish_bound(double limit, double best);
  void publish_cache_entry(const Configuration& configuration, int active, const Outcome& outcome);

  LcmBus& bus_;
  const Scene& scene_;
  PlannerSettings planner_;
  FarmCoordinatorSettings settings_;
  ZmqDispatcher dispatcher_;
  std::string scene_hash_;
  std::string advertise_;
  std::string sender_id_;
  struct Preloaded {
    Configuration configuration;
    int active;
    Outcome outcome;
  };
  std::vector<Preloaded> preloaded_;
  std::int64_t seq_ = 0;                       // of the plan's messages; heartbeats count their own
  std::atomic<std::int64_t> work_refused_{0};  // the work plane's refusals, as of the planner's last progress
};

// `endpoint` with a wildcard or 0.0.0.0 host replaced by this host's first non-loopback IPv4
// address (127.0.0.1 if it has none).
std::string advertised(const std::string& endpoint);

}  // namespace sda
