#include "common/search/virtual_farm_dispatcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "common/search/thread_pool_dispatcher.h"

namespace sda {

namespace {

// [s] of CPU time this thread has used: a simulation runs on one thread, and its CPU time is
// what a worker of its own would take, however many other processes share this machine's cores.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

// The real simulator, timed: each job's CPU time on its own thread (not its wall time, which a
// shared machine stretches), by the serial that stands in for its id.
class VirtualFarmDispatcher::Timed final : public Simulator {
 public:
  explicit Timed(const Simulator& inner) : inner_(inner) {}
  Outcome simulate(const Job& job) const override {
    const double start = thread_cpu_seconds();
    Outcome out = inner_.simulate(job);
    const double seconds = thread_cpu_seconds() - start;
    const std::lock_guard<std::mutex> lock(mutex_);
    seconds_[job.id] = seconds;
    return out;
  }
  Outcome settle(const Configuration& c) const override { return inner_.settle(c); }
  double take_seconds(std::int64_t serial) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = seconds_.find(serial);
    if (it == seconds_.end()) return 0;  // it threw before it was timed: failed at once
    const double s = it->second;
    seconds_.erase(it);
    return s;
  }

 private:
  const Simulator& inner_;
  mutable std::mutex mutex_;
  mutable std::map<std::int64_t, double> seconds_;
};

VirtualFarmDispatcher::VirtualFarmDispatcher(const Simulator& simulator, VirtualFarmSettings settings)
    : settings_(settings), timed_(std::make_unique<Timed>(simulator)) {
  if (settings_.lanes < 1 || settings_.threads < 1)
    throw std::invalid_argument("a virtual farm needs at least one worker and one real thread");
  if (!(settings_.latency >= 0) || !(settings_.job_time >= 0) || !std::isfinite(settings_.latency) ||
      !std::isfinite(settings_.job_time))
    throw std::invalid_argument("a virtual farm's latency and job time must be finite and ≥ 0");
  real_ = std::make_unique<ThreadPoolDispatcher>(*timed_, settings_.threads);
}

VirtualFarmDispatcher::~VirtualFarmDispatcher() = default;

void VirtualFarmDispatcher::submit(const Job& job) {
  queue_.push_back(job);
  start_queued();
}

// Free lanes take the queued jobs that a farm's dispatcher would send first: the highest
// priority, the first submitted among equals. Each starts now on the virtual clock and is
// simulated for real, the earliest virtual start first.
void VirtualFarmDispatcher::start_queued() {
  while (static_cast<int>(running_.size()) < settings_.lanes && !queue_.empty()) {
    auto best = queue_.begin();
    for (auto it = queue_.begin(); it != queue_.end(); ++it)
      if (it->priority > best->priority) best = it;
    Job job = std::move(*best);
    queue_.erase(best);
    const std::int64_t serial = ++serial_;
    running_[serial] = {job.id, now_, std::nullopt, 0};
    job.id = serial;
    job.priority = -serial;  // the real threads take the earliest started first
    real_->submit(job);
  }
}

void VirtualFarmDispatcher::take_real_outcome() {
  Outcome o = real_->wait_any();
  const double seconds = timed_->take_seconds(o.job_id);
  const auto it = running_.find(o.job_id);
  if (it == running_.end()) return;  // abandoned while it ran
  Running& r = it->second;
  o.job_id = r.job_id;
  r.finish = r.start + (settings_.job_time > 0 ? settings_.job_time : seconds) + settings_.latency;
  r.outcome = std::move(o);
}

std::optional<Outcome> VirtualFarmDispatcher::wait_any_for(double seconds) {
  if (running_.empty()) return std::nullopt;  // nothing submitted is outstanding
  for (;;) {
    // The first to finish is known once no job still simulating started before its finish.
    auto first = running_.end();
    double unknown_start = std::numeric_limits<double>::infinity();
    for (auto it = running_.begin(); it != running_.end(); ++it) {
      if (!it->second.outcome)
        unknown_start = std::min(unknown_start, it->second.start);
      else if (first == running_.end() || it->second.finish < first->second.finish)
        first = it;  // equal finishes: the earliest started (serials ascend)
    }
    if (first == running_.end() || unknown_start < first->second.finish) {
      take_real_outcome();
      continue;
    }
    if (first->second.finish > now_ + seconds) {
      now_ += seconds;
      return std::nullopt;
    }
    now_ = std::max(now_, first->second.finish);
    busy_ += first->second.finish - first->second.start;
    ++jobs_;
    Outcome out = std::move(*first->second.outcome);
    running_.erase(first);
    start_queued();
    return out;
  }
}

int VirtualFarmDispatcher::cancel_queued() {
  const int n = static_cast<int>(queue_.size());
  queue_.clear();
  return n;
}

int VirtualFarmDispatcher::abandon() {
  const int n = cancel_queued() + static_cast<int>(running_.size());
  running_.clear();  // their real outcomes, when they come, are dropped
  real_->cancel_queued();
  return n;
}

VirtualFarmFigures VirtualFarmDispatcher::figures() const {
  VirtualFarmFigures f;
  f.lanes = settings_.lanes;
  f.latency = settings_.latency;
  f.job_time = settings_.job_time;
  f.virtual_time = now_;
  f.real_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - made_).count();
  f.busy = busy_;
  f.jobs = jobs_;
  return f;
}

}  // namespace sda
