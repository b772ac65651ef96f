#include "common/search/thread_pool_dispatcher.h"

#include <chrono>

#include <stdexcept>

namespace sda {

ThreadPoolDispatcher::ThreadPoolDispatcher(const Simulator& simulator, int threads, std::function<void()> on_done)
    : simulator_(&simulator), on_done_(std::move(on_done)) {
  if (threads < 1) throw std::invalid_argument("the embedded farm needs at least one simulator thread");
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

ThreadPoolDispatcher::~ThreadPoolDispatcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  job_ready_.notify_all();
  for (auto& t : threads_) t.join();
}

void ThreadPoolDispatcher::submit(const Job& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(job);
  }
  job_ready_.notify_one();
}

std::optional<Outcome> ThreadPoolDispatcher::wait_any_for(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!outcome_ready_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return !done_.empty(); }))
    return std::nullopt;
  Outcome out = std::move(done_.front());
  done_.pop_front();
  return out;
}

std::optional<Outcome> ThreadPoolDispatcher::try_take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_.empty()) return std::nullopt;
  Outcome out = std::move(done_.front());
  done_.pop_front();
  return out;
}

int ThreadPoolDispatcher::busy() {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(queue_.size()) + running_;
}

int ThreadPoolDispatcher::cancel_queued() {
  std::lock_guard<std::mutex> lock(mutex_);
  const int n = static_cast<int>(queue_.size());
  queue_.clear();
  return n;
}

void ThreadPoolDispatcher::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      job_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      // Highest priority first; among equals, first submitted first.
      auto best = queue_.begin();
      for (auto it = queue_.begin(); it != queue_.end(); ++it)
        if (it->priority > best->priority) best = it;
      job = std::move(*best);
      queue_.erase(best);
      ++running_;
    }
    // The whole job sits inside this: whatever a simulator layer throws (a cost tracker refusing
    // weights of 1e300, a grasp planner) is that job's answer, and the thread goes on.
    Outcome out;
    try {
      out = simulator_->simulate(job);
    } catch (const std::exception& e) {
      out = failed_outcome(job, e.what());
    } catch (...) {
      out = failed_outcome(job, "the simulator threw an unknown exception");
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(out));
      --running_;
    }
    outcome_ready_.notify_all();
    if (on_done_) on_done_();
  }
}

}  // namespace sda
