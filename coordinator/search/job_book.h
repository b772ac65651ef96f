// The search's simulations at a dispatcher: which are out, which have arrived and wait to be
// used, and which are no longer wanted. Counts every simulation run and every one the search
// used (SearchStatistics::simulations_run, simulations_unnecessary).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <set>

#include "common/search/job.h"
#include "common/search/job_dispatcher.h"

namespace sda {

class JobBook {
 public:
  explicit JobBook(JobDispatcher& dispatcher) : dispatcher_(dispatcher) {}  // borrowed

  // Gives the job the next id and sends it; returns the id.
  std::int64_t submit(Job job);
  // Fewer jobs out than the dispatcher runs at once: speculation may use the rest.
  bool lanes_idle() const { return in_flight_ < dispatcher_.capacity(); }
  std::int64_t in_flight() const { return in_flight_; }
  bool arrived(std::int64_t job) const { return arrived_.count(job) > 0; }
  // Waits up to `seconds` for one outcome. Shows it to `on_arrival` (where it sits in the tree
  // is the caller's), then keeps it for take() unless it was discarded. False if none came.
  bool receive(double seconds, const std::function<void(const Outcome&)>& on_arrival);
  // The arrived outcome of `job`, used by the search.
  Outcome take(std::int64_t job);
  // The last outcome taken was not used after all (it is asked for again).
  void untake() { --used_; }
  // Not wanted any more: dropped now if it has arrived, else when it does.
  void discard(std::int64_t job);
  // Ends the search's business: drops what is queued (with stopped_early, also what workers
  // have out), and waits for the rest.
  void drain(bool stopped_early);

  std::int64_t run() const { return run_; }
  std::int64_t used() const { return used_; }

 private:
  JobDispatcher& dispatcher_;
  std::map<std::int64_t, Outcome> arrived_;  // received, not yet used
  std::set<std::int64_t> discard_;           // out, not wanted any more
  std::int64_t next_job_ = 1;
  std::int64_t in_flight_ = 0;
  std::int64_t run_ = 0;
  std::int64_t used_ = 0;
};

}  // namespace sda
