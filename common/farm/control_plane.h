// The control plane's messages as the code above the wire reads them (heartbeats, progress,
// bounds, the final plan) and their publishing, subscribing and decoding on an LcmBus. What is
// not known is empty (std::optional), what is infinite is infinity, a status is its enum: the
// wire's "< 0 means none" and its role and status codes stay in control_plane.cc.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/farm/lcm_bus.h"
#include "common/farm/wire_header.h"
#include "common/search/job.h"
#include "common/search/plan_status.h"

namespace sda {

enum class SenderRole { coordinator, worker };

// SDA_HEARTBEAT, about once a second from every process: liveness, and a coordinator's endpoint.
struct Heartbeat {
  WireHeader header;
  std::string sender_id;           // "<host>:<pid>:<role>"
  std::optional<SenderRole> role;  // empty: a role this build does not know
  std::string work_endpoint;       // a coordinator's ZeroMQ endpoint; "" from a worker
  int threads = 0;                 // a worker's simulation threads
  int busy = 0;                    // a worker's jobs held; a coordinator's jobs in flight
  std::int64_t refused = 0;        // input refused since the process started
  std::string engine;              // as the sender names it: "simbody", "mujoco"
  std::int64_t jobs = 0;           // a worker's jobs answered since it started
};

// SDA_PROGRESS, about once a second while a plan runs, and once with its final counts.
struct Progress {
  WireHeader header;
  std::int64_t full_tree = 0, simulated = 0, pruned = 0, in_flight = 0;
  int workers = 0;                  // heard from in the last few seconds
  std::optional<double> best_cost;  // empty while no sequence is complete
  double lower_bound = 0;           // proven; infinity when no finite order exists
  double elapsed = 0;               // [s] since the plan started
  std::string scene_name;
};

// SDA_BOUND, on every improvement: what a branch must beat.
struct Bound {
  WireHeader header;
  std::optional<double> limit;  // the K-th best sequence's cost; empty while fewer than K exist
  std::optional<double> best;   // the best one's; empty while none exists
  int top_k = 0;
};

// SDA_PLAN, once, at the end of a plan.
struct PlanSummary {
  struct Step {
    std::string object_name;
    int object = 0;   // index into the scene's objects
    double cost = 0;  // the last step's is 0: nothing is left to disturb
  };
  WireHeader header;
  std::string scene_name;
  std::vector<Step> steps;           // the best sequence, first removed first; empty when none
  std::optional<double> cost;        // Σ step costs; empty when no finite sequence exists
  std::optional<PlanStatus> status;  // empty: a status this build does not know
  double lower_bound = 0;            // proven; infinity when no finite order exists
  std::int64_t simulated = 0, full_tree = 0;
  double wall_time = 0;  // [s]
};

// SDA_CACHE, per outcome the search consumed: enough to rebuild its similarity cache from a log.
struct CacheEntry {
  WireHeader header;
  std::string scene_hash;       // the scene bundle's: entries of other scenes are never reused
  Configuration configuration;  // before the removal
  int active = -1;              // one of its objects
  Outcome outcome;
};

// Each on its channel (lcm_bus.h), sealed when the bus has a farm key.
void publish(LcmBus& bus, const Heartbeat& message);
void publish(LcmBus& bus, const Progress& message);
void publish(LcmBus& bus, const Bound& message);
void publish(LcmBus& bus, const PlanSummary& message);
void publish(LcmBus& bus, const CacheEntry& message);  // the outcome's worker goes with it

// Handlers run on the thread calling bus.handle(); what does not decode is counted by the bus.
void on_heartbeat(LcmBus& bus, std::function<void(const Heartbeat&)> handler);
void on_progress(LcmBus& bus, std::function<void(const Progress&)> handler);
void on_bound(LcmBus& bus, std::function<void(const Bound&)> handler);
void on_plan_summary(LcmBus& bus, std::function<void(const PlanSummary&)> handler);

// A logged message's bytes (already opened, if sealed); nullopt when they are not one such
// message. `channel` names it in nothing but the decoder's checks.
std::optional<Heartbeat> decode_heartbeat(const std::vector<std::uint8_t>& bytes, const std::string& channel);
std::optional<Progress> decode_progress(const std::vector<std::uint8_t>& bytes, const std::string& channel);
std::optional<Bound> decode_bound(const std::vector<std::uint8_t>& bytes, const std::string& channel);
std::optional<PlanSummary> decode_plan_summary(const std::vector<std::uint8_t>& bytes, const std::string& channel);
// Also nullopt when its configuration or outcome does not validate, or the active object is
// not in the configuration.
std::optional<CacheEntry> decode_cache_entry(const std::vector<std::uint8_t>& bytes, const std::string& channel);

}  // namespace sda
