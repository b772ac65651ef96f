// --workers, the simulator threads of a command that simulates: the core count by default, and
// at least 1. One flag, one check, for every command that has it.
#pragma once

#include <boost/program_options.hpp>

#include <algorithm>
#include <thread>

#include "apps/cli/usage_error.h"

namespace sda::cli {

inline int core_count() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

inline void add_workers_flag(boost::program_options::options_description& options, int& workers,
                             const char* help = "simulator threads (default: the core count)") {
  workers = core_count();
  options.add_options()("workers", boost::program_options::value(&workers)->default_value(workers), help);
}

// Throws UsageError unless there is at least one simulator thread.
inline void check_workers(int workers) {
  if (workers < 1) throw UsageError("--workers must be at least 1");
}

}  // namespace sda::cli
