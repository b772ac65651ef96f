// A farm of N workers on a virtual clock, so that what N machines decide in T seconds can be
// measured on two cores (docs/scaling.md#the-virtual-farm). Every job runs on the real
// simulator, on a few real threads; on the virtual clock it occupies one of N lanes from when a
// lane is free for its own measured simulation time (or a fixed job time) plus a dispatch
// latency. Outcomes are handed out in the order of their virtual finish, and waits count
// virtual seconds: a planner given now() as its clock stops at a time limit in virtual seconds.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "common/search/job_dispatcher.h"
#include "common/search/simulator.h"

namespace sda {

class ThreadPoolDispatcher;

struct VirtualFarmSettings {
  int lanes = 64;          // the virtual workers
  int threads = 2;         // real simulator threads
  double latency = 0.002;  // [s] per job: its round trip and the propagation of what it changes
  double job_time = 0;     // [s] > 0: every job takes this long instead of its measured time
};

// What the virtual farm did, for reports.
struct VirtualFarmFigures {
  int lanes = 0;
  double latency = 0, job_time = 0;  // [s] the settings
  double virtual_time = 0;           // [s] on the virtual clock
  double real_time = 0;              // [s] since the dispatcher was made
  double busy = 0;                   // [lane·s] lanes occupied by jobs that finished
  std::int64_t jobs = 0;             // finished
  double busy_fraction() const { return virtual_time > 0 ? busy / (lanes * virtual_time) : 0; }
};

class VirtualFarmDispatcher final : public JobDispatcher {
 public:
  // `simulator` is borrowed; its simulate() must be safe to call from several threads.
  VirtualFarmDispatcher(const Simulator& simulator, VirtualFarmSettings settings);
  ~VirtualFarmDispatcher() override;
  VirtualFarmDispatcher(const VirtualFarmDispatcher&) = delete;
  VirtualFarmDispatcher& operator=(const VirtualFarmDispatcher&) = delete;

  void submit(const Job& job) override;
  // The outcome that finishes first on the virtual clock, if it finishes within `seconds` of
  // virtual time; else the clock moves on by `seconds` and nullopt.
  std::optional<Outcome> wait_any_for(double seconds) override;
  int cancel_queued() override;
  int abandon() override;
  int capacity() const override { return settings_.lanes; }

  double now() const { return now_; }  // [s] virtual, since the dispatcher was made
  VirtualFarmFigures figures() const;

 private:
  struct Running {
    std::int64_t job_id = 0;  // the submitter's
    double start = 0;         // [s] virtual
    std::optional<Outcome> outcome;
    double finish = 0;  // [s] virtual, once the outcome is known
  };
  class Timed;

  void start_queued();
  void take_real_outcome();

  VirtualFarmSettings settings_;
  std::unique_ptr<Timed> timed_;
  std::unique_ptr<ThreadPoolDispatcher> real_;
  std::vector<Job> queue_;  // submitted, no lane yet, in submission order
  // On a lane, by a serial of our own: job ids repeat from one plan to the next, and a job
  // abandoned by one plan may still be running when the next submits its own.
  std::map<std::int64_t, Running> running_;
  std::int64_t serial_ = 0;
  double now_ = 0;
  double busy_ = 0;
  std::int64_t jobs_ = 0;
  std::chrono::steady_clock::time_point made_ = std::chrono::steady_clock::now();
};

}  // namespace sda
