// One independent pile's jobs through another dispatcher (a farm's work plane): each job is sent
// with the other piles in its context, and each outcome that comes back is checked by the
// pile's certificate (independent_piles.h), as PileSimulator does in one process.
#pragma once

#include <map>
#include <mutex>

#include "common/search/job_dispatcher.h"
#include "worker/simulation/independent_piles.h"

namespace sda {

class PileDispatcher final : public JobDispatcher {
 public:
  // `inner` and `scene` are borrowed. `others` holds every object of the other piles at rest.
  PileDispatcher(JobDispatcher& inner, const Scene& scene, Configuration others)
      : inner_(inner), certificate_(scene, std::move(others)) {}

  void submit(const Job& job) override;
  std::optional<Outcome> wait_any_for(double seconds) override;
  int cancel_queued() override { return inner_.cancel_queued(); }
  int abandon() override { return inner_.abandon(); }
  int capacity() const override { return inner_.capacity(); }

  bool independent() const { return certificate_.independent(); }
  std::string breach() const { return certificate_.breach(); }

 private:
  struct Sent {  // what the certificate needs of a job out
    Configuration configuration;
    int active;
  };
  JobDispatcher& inner_;
  PileCertificate certificate_;
  std::mutex mutex_;
  std::map<std::int64_t, Sent> sent_;  // by job id; a dropped job's entry stays until this ends
};

}  // namespace sda
