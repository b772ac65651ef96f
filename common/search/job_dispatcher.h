// Where the planner sends jobs and gets outcomes back: the seam between search and transport.
// Embedded threads implement it here; the farm adds a ZeroMQ implementation.
#pragma once

#include "common/search/job.h"

namespace sda {

class JobDispatcher {
 public:
  virtual ~JobDispatcher() = default;
  virtual void submit(const Job& job) = 0;
  // Blocks until some submitted job has finished and returns its outcome (any order).
  virtual Outcome wait_any() = 0;
  // Drops jobs not yet started; returns how many. Their outcomes never arrive.
  virtual int cancel_queued() = 0;
  // Simulations that can run at once.
  virtual int capacity() const = 0;
};

}  // namespace sda
