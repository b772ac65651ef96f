// The sda-worker process: finds a coordinator (told one, or from the coordinators' LCM
// heartbeats), works for it through FarmWorker, sends its own heartbeats, and outlives it:
// when the coordinator falls silent and another one is heard, it joins that one.
#pragma once

#include <atomic>
#include <string>

#include "common/farm/lcm_bus.h"
#include "common/farm/zmq_context.h"
#include "worker/farm/farm_worker.h"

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

 private:
  ZmqContext& context_;
  LcmBus& bus_;
  WorkerProcessSettings settings_;
  SimulatorFactory factory_;
  mutable std::mutex mutex_;
  std::vector<std::string> history_;
  std::atomic<std::int64_t> jobs_{0};
};

}  // namespace sda
