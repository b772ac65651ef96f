#include "coordinator/search/job_book.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace sda {

std::int64_t JobBook::submit(Job job) {
  job.id = next_job_++;
  const std::int64_t id = job.id;
  dispatcher_.submit(job);
  ++in_flight_;
  return id;
}

bool JobBook::receive(double seconds, const std::function<void(const Outcome&)>& on_arrival) {
  std::optional<Outcome> arrived = dispatcher_.wait_any_for(seconds);
  if (!arrived) return false;
  --in_flight_;
  ++run_;
  if (on_arrival) on_arrival(*arrived);
  const std::int64_t id = arrived->job_id;
  if (discard_.erase(id) == 0) arrived_[id] = std::move(*arrived);
  return true;
}

Outcome JobBook::take(std::int64_t job) {
  const auto it = arrived_.find(job);
  if (it == arrived_.end()) throw std::logic_error("job " + std::to_string(job) + " taken before it arrived");
  Outcome o = std::move(it->second);
  arrived_.erase(it);
  ++used_;
  return o;
}

void JobBook::discard(std::int64_t job) {
  if (arrived_.erase(job) == 0) discard_.insert(job);
}

void JobBook::drain(bool stopped_early) {
  in_flight_ -= stopped_early ? dispatcher_.abandon() : dispatcher_.cancel_queued();
  while (in_flight_ > 0) {
    dispatcher_.wait_any();
    --in_flight_;
    ++run_;
  }
}

}  // namespace sda
