// The sda-worker process: finds a coordinator (told one, or from the coordinators' LCM
// heartbeats), works for it through FarmWorker, sends its own heartbeats, and outlives it:
// when the coordinator falls silent and another one is heard, it joins that one.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/farm/lcm_bus.h"
#include "common/farm/zmq_context.h"
#include "worker/farm/coordinator_discovery.h"
#include "worker/farm/farm_worker.h"
#include "worker/farm/worker_thread.h"

namespace sda {

struct WorkerProcessSettings {
  std::string coordinator;          // fixed work endpoint; "" to discover one on LCM
  FarmWorkerSettings worker;        // threads, farm id, worker id, scene folder
  double heartbeat_interval = 1.0;  // [s]
  double coordinator_silence = 5;   // [s] without its heartbeat, a coordinator is gone
};

class WorkerProcess {
 public:
  // Both borrowed. Only this object calls bus.handle().
  WorkerProcess(ZmqContext& context, LcmBus& bus, WorkerProcessSettings settings, SimulatorFactory factory);
  // Works until `stop` becomes true.
  void run(const std::atomic<bool>& stop);
  // The coordinator endpoints worked for, in order.
  std::vector<std::string> coordinators() const;
  // Jobs taken, over every coordinator worked for.
  std::int64_t jobs() const { return jobs_; }
  // Input refused, by kind, over the process's life (also in its heartbeats, as their sum).
  struct Refused {
    std::int64_t lcm_malformed = 0;       // control-plane messages that were not one message
    std::int64_t unauthenticated = 0;     // with a farm key: control-plane messages without its tag
    std::int64_t lcm_overflowed = 0;      // control-plane messages dropped with the bus's inbox full (a flood)
    std::int64_t work_malformed = 0;      // work-plane frames likewise, or jobs naming what is not there
    std::int64_t bad_endpoints = 0;       // heartbeats naming an endpoint ZeroMQ cannot connect to
    std::int64_t work_loop_failures = 0;  // a work loop that threw and was started again
    std::int64_t total() const {
      return lcm_malformed + unauthenticated + lcm_overflowed + work_malformed + bad_endpoints + work_loop_failures;
    }
  };
  Refused refused() const;

 private:
  // Stops the current worker, if any, and works for `endpoint` on a new one. False when ZeroMQ
  // cannot connect there (a discovered endpoint; the user's own --coordinator throws).
  bool work_for(std::string endpoint);
  void stop_working();
  void publish_heartbeat(std::int64_t seq);

  ZmqContext& context_;
  LcmBus& bus_;
  WorkerProcessSettings settings_;
  SimulatorFactory factory_;
  CoordinatorDiscovery discovery_;  // fed by the heartbeats bus_.handle() delivers to run()
  std::shared_ptr<LiveBounds> bounds_ = std::make_shared<LiveBounds>();  // heard on LCM, for running jobs
  mutable std::mutex mutex_;               // guards what refused() and coordinators() read: the two below
  std::unique_ptr<WorkerThread> current_;  // working for endpoint_, or none
  std::vector<std::string> history_;
  std::string endpoint_;
  std::atomic<std::int64_t> jobs_{0};
  std::int64_t answered_ = 0;  // outcomes sent by the workers already stopped
  std::atomic<std::int64_t> work_malformed_{0}, bad_endpoints_{0}, work_loop_failures_{0};
};

}  // namespace sda
