// One FarmWorker working on a thread of its own for this object's life: started when it is
// made, stopped and joined when it is stopped or destroyed. The thread's edge: nothing the
// work loop throws leaves it, and failed() then says so.
#pragma once

#include <atomic>
#include <thread>

#include "worker/farm/farm_worker.h"

namespace sda {

class WorkerThread {
 public:
  // Throws what FarmWorker's constructor throws (an endpoint ZeroMQ cannot connect to).
  WorkerThread(ZmqContext& context, FarmWorkerSettings settings, SimulatorFactory factory);
  ~WorkerThread() { stop(); }
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  // Stops the loop, joins it and returns its counters (again on later calls).
  FarmWorkerCounters stop();
  // Its loop threw and ended.
  bool failed() const { return failed_; }
  // Safe from any thread: busy(), malformed(), outcomes_sent().
  const FarmWorker& worker() const { return worker_; }

 private:
  FarmWorker worker_;
  std::atomic<bool> stop_{false}, failed_{false};
  std::thread thread_;
};

}  // namespace sda
