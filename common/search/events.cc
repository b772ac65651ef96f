#include "common/search/events.h"

#include <algorithm>

namespace sda {

bool fell(const Pose& before, const Pose& after) { return before.position.z() - after.position.z() > kFallHeight; }

bool tipped(const Pose& before, const Pose& after) {
  return rotation_angle_between(before.orientation, after.orientation) > kTipAngle;
}

int count_events(const Configuration& before, const Outcome& outcome) {
  int events = static_cast<int>(outcome.dropped.size());
  const Configuration& after = outcome.child;
  for (std::size_t i = 0; i < after.objects.size(); ++i) {
    const auto it = std::lower_bound(before.objects.begin(), before.objects.end(), after.objects[i]);
    if (it == before.objects.end() || *it != after.objects[i]) continue;
    const Pose& a = before.poses[static_cast<std::size_t>(it - before.objects.begin())];
    if (fell(a, after.poses[i]) || tipped(a, after.poses[i])) ++events;
  }
  return events;
}

}  // namespace sda
