// The farm's work plane, worker side: the loop of an sda-worker process. Connects a DEALER to a
// coordinator, asks for as many jobs as it has threads, loads the scene bundle it is sent,
// simulates, and returns outcomes. It asks again about once a second, which is also its
// heartbeat. If the coordinator goes away, ZeroMQ reconnects when one binds there again.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/farm/farm_key.h"
#include "common/farm/zmq_context.h"
#include "common/scene/scene.h"
#include "common/search/simulator.h"
#include "worker/farm/live_bounds.h"

namespace sda {

struct FarmWorkerSettings {
  std::string coordinator;                  // the coordinator's work endpoint
  int threads = 1;                          // simulations at once
  EngineKind engine = EngineKind::simbody;  // what its simulator runs, advertised to coordinators
  std::string farm_id = "sda";
  std::string worker_id;                      // unique: "<host>:<pid>:worker" by default
  std::filesystem::path scene_dir;            // where received scene bundles are unpacked
  double request_interval = 1.0;              // [s] between work requests when nothing else happens
  std::shared_ptr<LiveBounds> bounds;         // bounds heard on LCM, applied to running jobs (optional)
  std::optional<FarmKey> key = std::nullopt;  // CURVE to a coordinator that has the same key
};

struct FarmWorkerCounters {
  std::int64_t jobs = 0, outcomes = 0, scenes = 0, malformed = 0, foreign = 0;
};

// Builds the simulator for a received scene (the real one, or a synthetic one in tests).
using SimulatorFactory = std::function<std::unique_ptr<Simulator>(const Scene&)>;

class FarmWorker {
 public:
  FarmWorker(ZmqContext& context, FarmWorkerSettings settings, SimulatorFactory factory);
  ~FarmWorker();
  FarmWorker(const FarmWorker&) = delete;
  FarmWorker& operator=(const FarmWorker&) = delete;

  // Works until `stop` becomes true (checked every 50 ms).
  void run(const std::atomic<bool>& stop);
  // Read it once run() has returned; from another thread while it runs, use the two below.
  FarmWorkerCounters counters() const;
  // Jobs held now, running or queued (for heartbeats); safe from any thread.
  int busy() const;
  // Work-plane input refused so far, as of the last loop; safe from any thread.
  std::int64_t malformed() const;
  // Outcomes sent so far; safe from any thread (as of the loop's last pass).
  std::int64_t outcomes_sent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string default_worker_id();

}  // namespace sda
