// What counts as an event of a removal, for the closed loop's tally and for the planner's
// optional price on events (PlannerSettings::event_cost): a passive object lost out of the
// workspace, fallen or turned over.
#pragma once

#include "common/geometry/pose.h"
#include "common/search/job.h"

namespace sda {

inline constexpr double kFallHeight = 0.05;  // [m] its centre dropped more than this: it fell
inline constexpr double kTipAngle = 0.5236;  // [rad] (30°) turned more than this: it tipped

bool fell(const Pose& before, const Pose& after);
bool tipped(const Pose& before, const Pose& after);

// The passive objects a removal from `before` dropped out of the workspace, or that fell or
// tipped in its child, each once. Zero for an outcome without a child (a failed step).
int count_events(const Configuration& before, const Outcome& outcome);

}  // namespace sda
