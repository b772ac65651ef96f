#include "worker/simulation/pile_dispatcher.h"

namespace sda {

void PileDispatcher::submit(const Job& job) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    sent_[job.id] = {job.configuration, job.active};
  }
  inner_.submit(certificate_.in_context(job));
}

std::optional<Outcome> PileDispatcher::wait_any_for(double seconds) {
  std::optional<Outcome> out = inner_.wait_any_for(seconds);
  if (!out) return out;
  Job job;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = sent_.find(out->job_id);
    if (it == sent_.end()) return out;  // not one of this pile's: cannot happen, nothing to check
    job.configuration = std::move(it->second.configuration);
    job.active = it->second.active;
    sent_.erase(it);
  }
  certificate_.check(job, *out);
  return out;
}

}  // namespace sda
