#include "worker/farm/live_bounds.h"

#include <limits>

namespace sda {

std::shared_ptr<std::atomic<double>> LiveBounds::limit_of(const std::string& plan_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& limit = limits_[plan_id];
  if (!limit) limit = std::make_shared<std::atomic<double>>(std::numeric_limits<double>::infinity());
  return limit;
}

void LiveBounds::update(const std::string& plan_id, double limit) {
  if (!(limit >= 0)) return;
  auto known = limit_of(plan_id);
  double current = known->load();
  while (limit < current && !known->compare_exchange_weak(current, limit)) {
  }
}

std::function<double()> LiveBounds::budget(const std::string& plan_id, double offset) {
  return [limit = limit_of(plan_id), offset] { return limit->load() - offset; };
}

}  // namespace sda
