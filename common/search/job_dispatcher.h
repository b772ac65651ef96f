// Where the planner sends jobs and gets outcomes back: the seam between search and transport.
// Embedded threads implement it here; the farm adds a ZeroMQ implementation.
#pragma once

#include <optional>

#include "common/search/job.h"

namespace sda {

class JobDispatcher {
 public:
  virtual ~JobDispatcher() = default;
  virtual void submit(const Job& job) = 0;
  // Waits up to `seconds` for some submitted job to finish and returns its outcome (any
  // order); nullopt when none finished in that time.
  virtual std::optional<Outcome> wait_any_for(double seconds) = 0;
  // Blocks until some submitted job has finished and returns its outcome.
  Outcome wait_any() {
    for (;;)
      if (std::optional<Outcome> o = wait_any_for(1.0)) return std::move(*o);
  }
  // Drops jobs not yet started; returns how many. Their outcomes never arrive.
  virtual int cancel_queued() = 0;
  // For a search that stopped early: drops every job it need not wait for, and returns how many.
  // Their outcomes never arrive. Here the queued ones; a farm also drops those out at workers.
  virtual int abandon() { return cancel_queued(); }
  // Simulations that can run at once.
  virtual int capacity() const = 0;
};

}  // namespace sda
