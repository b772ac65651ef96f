// Calls a function every `interval` seconds from a thread of its own until destroyed, joined on
// every path out: a farm process's heartbeats, which go on while its caller waits for workers.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace sda {

// `beat` is called with 0, 1, 2, … at once and then every `interval` [s].
class PeriodicThread {
 public:
  PeriodicThread(double interval, std::function<void(std::int64_t)> beat)
      : thread_([this, interval, beat = std::move(beat)] {
          std::int64_t beats = 0;
          std::unique_lock<std::mutex> lock(mutex_);
          while (!done_) {
            beat(beats++);
            wake_.wait_for(lock, std::chrono::duration<double>(interval), [&] { return done_; });
          }
        }) {}
  ~PeriodicThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  PeriodicThread(const PeriodicThread&) = delete;
  PeriodicThread& operator=(const PeriodicThread&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;  // last: starts once the members it uses exist
};

}  // namespace sda
