#include "worker/farm/worker_process.h"

#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "sda/bound_t.hpp"
#include "sda/heartbeat_t.hpp"

namespace sda {

using Clock = std::chrono::steady_clock;

WorkerProcess::WorkerProcess(ZmqContext& context, LcmBus& bus, WorkerProcessSettings settings, SimulatorFactory factory)
    : context_(context), bus_(bus), settings_(std::move(settings)), factory_(std::move(factory)) {
  if (settings_.worker.worker_id.empty()) settings_.worker.worker_id = default_worker_id();
}

std::vector<std::string> WorkerProcess::coordinators() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_;
}

void WorkerProcess::run(const std::atomic<bool>& stop) {
  std::map<std::string, Clock::time_point> heard;  // coordinator endpoint → last heartbeat
  std::set<std::string> unusable;                  // endpoints ZeroMQ refused: never tried again
  bus_.subscribe<heartbeat_t>(kHeartbeatChannel, [&](const heartbeat_t& m) {
    if (m.farm_id == settings_.worker.farm_id && m.role == heartbeat_t::ROLE_COORDINATOR && !m.work_endpoint.empty() &&
        !unusable.count(m.work_endpoint))
      heard[m.work_endpoint] = Clock::now();
  });
  // Bounds found after a job started stop it early (exceeds_budget) instead of at its end.
  auto bounds = std::make_shared<LiveBounds>();
  bus_.subscribe<bound_t>(kBoundChannel, [&](const bound_t& m) {
    if (m.farm_id == settings_.worker.farm_id) bounds->update(m.plan_id, m.limit);
  });

  std::string current;
  std::unique_ptr<FarmWorker> worker;
  std::atomic<bool> stop_worker{false}, worker_failed{false};
  std::thread thread;
  auto stop_current = [&] {
    if (!thread.joinable()) return;
    stop_worker = true;
    thread.join();
    jobs_ += worker->counters().jobs;
    answered_ += worker->counters().outcomes;
    work_malformed_ += worker->counters().malformed;
    worker_ = nullptr;
    worker.reset();
    stop_worker = false;
  };
  auto start = [&](const std::string& endpoint) {
    stop_current();
    current = endpoint;
    FarmWorkerSettings s = settings_.worker;
    s.coordinator = endpoint;
    s.bounds = bounds;
    try {
      worker = std::make_unique<FarmWorker>(context_, s, factory_);
    } catch (const std::exception& e) {           // "x" is no endpoint: zmq connect throws EINVAL
      if (!settings_.coordinator.empty()) throw;  // the user's own flag: say so and exit
      ++bad_endpoints_;
      unusable.insert(endpoint);
      heard.erase(endpoint);
      current.clear();
      return;
    }
    worker_ = worker.get();
    worker_failed = false;
    // The thread's edge: nothing a work loop throws may end the process. It is started again.
    thread = std::thread([&] {
      try {
        worker->run(stop_worker);
      } catch (const std::exception&) {
        worker_failed = true;
      }
    });
    std::lock_guard<std::mutex> lock(mutex_);
    history_.push_back(endpoint);
  };

  std::int64_t seq = 0;
  auto last_beat = Clock::now() - std::chrono::hours(1);
  const auto silence = std::chrono::duration<double>(settings_.coordinator_silence);
  if (!settings_.coordinator.empty()) start(settings_.coordinator);
  while (!stop) {
    bus_.handle(100);
    if (Clock::now() - last_beat > std::chrono::duration<double>(settings_.heartbeat_interval)) {
      heartbeat_t m;
      m.utime = now_utime();
      m.farm_id = settings_.worker.farm_id;
      m.seq = seq++;
      m.sender_id = settings_.worker.worker_id;
      m.role = heartbeat_t::ROLE_WORKER;
      m.threads = settings_.worker.threads;
      m.busy = worker ? worker->busy() : 0;
      m.refused = refused().total();
      m.engine = std::string(to_string(settings_.worker.engine));
      m.jobs = answered_ + (worker ? worker->outcomes_sent() : 0);
      bus_.publish(kHeartbeatChannel, m);
      last_beat = Clock::now();
    }
    if (worker_failed) {  // its loop threw: start it again, on the same endpoint
      ++work_loop_failures_;
      const std::string again = current;
      stop_current();
      start(again);
    }
    if (!settings_.coordinator.empty()) continue;  // told where to work: no discovery
    const bool current_alive = heard.count(current) && Clock::now() - heard[current] < silence;
    if (current_alive) continue;
    for (const auto& [endpoint, when] : heard)  // the most recently heard live coordinator
      if (Clock::now() - when < silence && endpoint != current) {
        start(endpoint);
        break;
      }
  }
  stop_current();
}

WorkerProcess::Refused WorkerProcess::refused() const {
  Refused r;
  r.lcm_malformed = bus_.malformed();
  r.unauthenticated = bus_.unauthenticated();
  r.lcm_overflowed = bus_.overflowed();
  r.work_malformed = work_malformed_;
  if (const FarmWorker* w = worker_) r.work_malformed += w->malformed();
  r.bad_endpoints = bad_endpoints_;
  r.work_loop_failures = work_loop_failures_;
  return r;
}

}  // namespace sda
