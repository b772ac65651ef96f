#include "worker/farm/worker_process.h"

#include <chrono>
#include <optional>

#include "common/farm/control_plane.h"
#include "common/farm/wire.h"

namespace sda {

using Clock = std::chrono::steady_clock;

WorkerProcess::WorkerProcess(ZmqContext& context, LcmBus& bus, WorkerProcessSettings settings, SimulatorFactory factory)
    : context_(context),
      bus_(bus),
      settings_(std::move(settings)),
      factory_(std::move(factory)),
      discovery_(settings_.coordinator_silence) {
  if (settings_.worker.worker_id.empty()) settings_.worker.worker_id = default_worker_id();
}

std::vector<std::string> WorkerProcess::coordinators() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_;
}

void WorkerProcess::run(const std::atomic<bool>& stop) {
  on_heartbeat(bus_, [this](const Heartbeat& m) {
    if (m.header.farm_id == settings_.worker.farm_id && m.role == SenderRole::coordinator)
      discovery_.heard(m.work_endpoint, Clock::now());
  });
  // Bounds found after a job started stop it early (exceeds_budget) instead of at its end.
  on_bound(bus_, [this](const Bound& m) {
    if (m.header.farm_id == settings_.worker.farm_id && m.limit) bounds_->update(m.header.plan_id, *m.limit);
  });

  const bool told = !settings_.coordinator.empty();  // told where to work: no discovery
  if (told) work_for(settings_.coordinator);
  const auto interval = std::chrono::duration<double>(settings_.heartbeat_interval);
  auto last_beat = Clock::now() - std::chrono::hours(1);
  for (std::int64_t seq = 0; !stop;) {
    bus_.handle(100);
    if (Clock::now() - last_beat > interval) {
      publish_heartbeat(seq++);
      last_beat = Clock::now();
    }
    if (current_ && current_->failed()) {  // its loop threw: start it again, on the same endpoint
      ++work_loop_failures_;
      work_for(endpoint_);
    }
    if (told) continue;
    if (const std::optional<std::string> other = discovery_.next(endpoint_, Clock::now()))
      if (!work_for(*other)) discovery_.refuse(*other);
  }
  stop_working();
}

bool WorkerProcess::work_for(std::string endpoint) {
  stop_working();
  FarmWorkerSettings s = settings_.worker;
  s.coordinator = endpoint;
  s.bounds = bounds_;
  std::unique_ptr<WorkerThread> next;
  try {
    next = std::make_unique<WorkerThread>(context_, s, factory_);
  } catch (const std::exception&) {             // "x" is no endpoint: zmq connect throws EINVAL
    if (!settings_.coordinator.empty()) throw;  // the user's own flag: say so and exit
    ++bad_endpoints_;
    return false;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  current_ = std::move(next);
  history_.push_back(endpoint);
  endpoint_ = std::move(endpoint);
  return true;
}

void WorkerProcess::stop_working() {
  std::unique_ptr<WorkerThread> stopped;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopped = std::move(current_);
    endpoint_.clear();
  }
  if (!stopped) return;
  const FarmWorkerCounters counters = stopped->stop();
  jobs_ += counters.jobs;
  answered_ += counters.outcomes;
  work_malformed_ += counters.malformed;
}

void WorkerProcess::publish_heartbeat(std::int64_t seq) {
  Heartbeat m;
  m.header = {settings_.worker.farm_id, "", seq, now_utime()};
  m.sender_id = settings_.worker.worker_id;
  m.role = SenderRole::worker;
  m.threads = settings_.worker.threads;
  m.busy = current_ ? current_->worker().busy() : 0;
  m.refused = refused().total();
  m.engine = std::string(to_string(settings_.worker.engine));
  m.jobs = answered_ + (current_ ? current_->worker().outcomes_sent() : 0);
  publish(bus_, m);
}

WorkerProcess::Refused WorkerProcess::refused() const {
  Refused r;
  r.lcm_malformed = bus_.malformed();
  r.unauthenticated = bus_.unauthenticated();
  r.lcm_overflowed = bus_.overflowed();
  r.work_malformed = work_malformed_;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (current_) r.work_malformed += current_->worker().malformed();
  }
  r.bad_endpoints = bad_endpoints_;
  r.work_loop_failures = work_loop_failures_;
  return r;
}

}  // namespace sda
