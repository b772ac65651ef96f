// The embedded farm: N threads, each running one simulation at a time on a shared simulator.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "common/search/job_dispatcher.h"
#include "common/search/simulator.h"

namespace sda {

class ThreadPoolDispatcher final : public JobDispatcher {
 public:
  // `simulator` is borrowed; its simulate() must be safe to call from several threads.
  // `on_done`, if given, is called (on the simulating thread) after each outcome is ready.
  ThreadPoolDispatcher(const Simulator& simulator, int threads, std::function<void()> on_done = {});
  ~ThreadPoolDispatcher() override;
  ThreadPoolDispatcher(const ThreadPoolDispatcher&) = delete;
  ThreadPoolDispatcher& operator=(const ThreadPoolDispatcher&) = delete;

  void submit(const Job& job) override;
  // A simulation that throws answers as simulation_failed (failed_outcome).
  std::optional<Outcome> wait_any_for(double seconds) override;
  int cancel_queued() override;
  // An outcome that is ready, without waiting; nullopt when none is.
  std::optional<Outcome> try_take();
  // Jobs queued or running.
  int busy();
  int capacity() const override { return static_cast<int>(threads_.size()); }

 private:
  void work();

  const Simulator* simulator_;
  std::function<void()> on_done_;
  std::mutex mutex_;
  std::condition_variable job_ready_, outcome_ready_;
  std::deque<Job> queue_;
  std::deque<Outcome> done_;
  int running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace sda
