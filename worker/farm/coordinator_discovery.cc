#include "worker/farm/coordinator_discovery.h"

namespace sda {

void CoordinatorDiscovery::heard(const std::string& endpoint, Clock::time_point at) {
  if (endpoint.empty() || refused_.count(endpoint)) return;
  Clock::time_point& last = heard_[endpoint];
  if (at > last) last = at;
}

void CoordinatorDiscovery::refuse(const std::string& endpoint) {
  refused_.insert(endpoint);
  heard_.erase(endpoint);
}

bool CoordinatorDiscovery::alive(const std::string& endpoint, Clock::time_point now) const {
  const auto it = heard_.find(endpoint);
  return it != heard_.end() && now - it->second < silence_;
}

std::optional<std::string> CoordinatorDiscovery::next(const std::string& current, Clock::time_point now) const {
  if (alive(current, now)) return std::nullopt;
  std::optional<std::string> latest;
  Clock::time_point latest_at{};
  for (const auto& [endpoint, at] : heard_)
    if (endpoint != current && now - at < silence_ && (!latest || at > latest_at)) latest = endpoint, latest_at = at;
  return latest;
}

}  // namespace sda
