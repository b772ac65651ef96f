// `sda replay`: what an lcm-logger log of a farm run says about its plan — the plan, each
// step's outcome as simulated, and a timeline: when the first complete sequence was found, when
// the search proved the optimum, and how busy each worker was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/farm/farm_key.h"
#include "common/search/job.h"

namespace sda {

struct ReplayStep {
  std::string object_name;
  double cost = 0;
  bool simulated = true;  // false for the last object
  bool found = false;     // its outcome was in the log (a cache entry)
  Outcome outcome;
};

struct ReplayWorker {
  std::string id;
  int threads = 0;
  std::int64_t jobs = 0;    // outcomes of this plan it returned (cache entries naming it)
  double busy_seconds = 0;  // Σ those outcomes' wall time
  double utilisation = 0;   // busy_seconds / (threads × the plan's duration)
  std::int64_t heartbeats = 0;
};

struct ReplayProgress {
  double t = 0;  // [s] since the plan started
  std::int64_t simulated = 0, pruned = 0, in_flight = 0, full_tree = 0;
  int workers = 0;
  std::optional<double> best;  // empty while no sequence is complete
};

struct Replay {
  std::string farm_id, plan_id, scene;
  bool finished = false;  // a plan summary was logged
  std::vector<ReplayStep> steps;
  std::optional<double> cost;         // empty: no finite sequence (or not finished)
  std::string status;                 // how the search stopped: optimal | gap_reached | time_limit | interrupted
  std::optional<double> lower_bound;  // proven; empty while not finished, infinity when infinite
  std::int64_t simulated = 0, full_tree = 0, cache_entries = 0;
  double wall_time = 0;                // [s] as the coordinator measured it
  double time_to_first_sequence = -1;  // [s] first bound with a complete sequence
  double time_to_proof = -1;           // [s] the plan summary: the search ended, the optimum proven
  std::vector<ReplayWorker> workers;
  std::vector<ReplayProgress> progress;
  std::int64_t malformed = 0;        // messages of the plan that did not decode (counted, skipped)
  std::int64_t unauthenticated = 0;  // with a farm key: messages without its tag (skipped)
};

// Reads `log_file`. The plan is `plan_id`, or, if empty, the last plan that finished in the log
// (else the last one seen). A keyed farm's log needs its `key`. Throws std::runtime_error when the
// file is unreadable or holds no plan.
Replay replay_log(const std::string& log_file, const std::string& plan_id = "", const FarmKey* key = nullptr);

// The timeline and the plan, for a terminal.
std::string replay_summary(const Replay& replay);
// The rebuilt report as JSON (the plan, every step's outcome, the timeline, versions).
std::string replay_report_json(const Replay& replay, const std::string& log_file);

}  // namespace sda
