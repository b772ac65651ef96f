// The farm's work plane, coordinator side: jobs to sda-worker processes over ZeroMQ. The
// coordinator binds a ROUTER; workers connect DEALERs, ask for work with their free slots, get
// the scene bundle once, then jobs, and send outcomes back.
// - Leases: a job goes back to the queue when its deadline passes or its worker falls silent.
// - Counted and dropped: a second outcome for a job (its first one won), an outcome for a job
//   not out, messages of another farm or plan, and malformed messages.
// Everything happens on the caller's thread, inside submit() and wait_any().
#pragma once

#include <optional>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/farm/farm_key.h"
#include "common/farm/scene_bundle.h"
#include "common/farm/zmq_context.h"
#include "common/search/job_dispatcher.h"

namespace sda {

struct WorkPlaneSettings {
  std::string farm_id = "sda";
  std::string plan_id;
  EngineKind engine = EngineKind::simbody;  // jobs go only to workers that simulate with it
  double job_deadline = 600;                // [s] a job out longer than this is given to another worker
  double worker_silence = 10;               // [s] a worker not heard from for this long is gone; its jobs are redone
  // With a key, the ROUTER is a CURVE server that lets in only the farm's workers (docs/security.md).
  std::optional<FarmKey> key = std::nullopt;
};

struct WorkPlaneCounters {
  std::int64_t jobs_sent = 0, outcomes = 0, duplicates = 0, stale = 0, foreign = 0, malformed = 0, requeued = 0;
  std::int64_t scenes_sent = 0;
  std::int64_t abandoned = 0;     // jobs out at workers when a stopped search stopped waiting for them
  std::int64_t other_engine = 0;  // work requests from workers of another engine: given no jobs
  // Outcomes refused: from a peer the job was not leased to, or that cannot be the job's
  // (docs/security.md). The job stays out, and its lease redoes it.
  std::int64_t not_leased = 0, implausible = 0;
  // With a key: CURVE handshakes the ZAP handler refused (a client key that is not the farm's).
  std::int64_t handshakes_refused = 0;
  // Connections ZeroMQ closed: a worker that left, or a peer whose frame was over the 16 MB
  // limit (ZeroMQ does not say which).
  std::int64_t connections_closed = 0;
  // Input refused in all: what a coordinator's heartbeat reports.
  std::int64_t refused() const { return malformed + foreign + not_leased + implausible + handshakes_refused; }
};

// Every counter by name, for the summary and the report.
std::vector<std::pair<std::string, std::int64_t>> named_counters(const WorkPlaneCounters& c);

class ZmqDispatcher final : public JobDispatcher {
 public:
  // Binds `endpoint` (tcp://*:5555, tcp://127.0.0.1:*, inproc://name, ipc://path).
  ZmqDispatcher(ZmqContext& context, const std::string& endpoint, SceneBundle scene, WorkPlaneSettings settings);
  ~ZmqDispatcher() override;

  void submit(const Job& job) override;
  std::optional<Outcome> wait_any_for(double seconds) override;
  int cancel_queued() override;
  // The queue and every job out at a worker: a late outcome of one is counted stale.
  int abandon() override;
  int capacity() const override;  // slots of the workers heard from

  // Jobs from now on are plan `plan_id`'s (the next part of a plan made of parts, such as one
  // independent pile): nothing of the plan before is waited for, and its late outcomes are
  // counted stale. Job ids may start again.
  void begin_plan(std::string plan_id);
  const std::string& plan_id() const;

  std::string endpoint() const;  // as bound, with a wildcard port resolved
  WorkPlaneCounters counters() const;
  int workers() const;  // workers heard from and not silent

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sda
