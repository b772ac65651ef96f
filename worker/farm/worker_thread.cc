#include "worker/farm/worker_thread.h"

namespace sda {

WorkerThread::WorkerThread(ZmqContext& context, FarmWorkerSettings settings, SimulatorFactory factory)
    : worker_(context, std::move(settings), std::move(factory)) {
  thread_ = std::thread([this] {
    try {
      worker_.run(stop_);
    } catch (...) {
      failed_ = true;
    }
  });
}

FarmWorkerCounters WorkerThread::stop() {
  if (thread_.joinable()) {
    stop_ = true;
    thread_.join();
  }
  return worker_.counters();
}

}  // namespace sda
