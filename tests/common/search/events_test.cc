// Tests common/search/events.h: what the closed loop tallies and the planner's event cost prices.
#include "common/search/events.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sda {
namespace {

// Three passive objects standing level, plus the active one (index 3) taken out.
Configuration pile() {
  Configuration c;
  for (int i = 0; i < 4; ++i) {
    c.objects.push_back(i);
    Pose p;
    p.position = {0.3 * i, 0, 0.5};
    c.poses.push_back(p);
  }
  return c;
}

Outcome left_as_it_was(const Configuration& before) {
  Outcome o;
  o.child = without(before, 3);
  return o;
}

Eigen::Quaterniond turned_about_x(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d::UnitX()));
}

TEST(Events, NothingMovedIsNoEvent) {
  const Configuration before = pile();
  EXPECT_EQ(count_events(before, left_as_it_was(before)), 0);
}

// The thresholds: a centre 5 cm lower fell, a body turned 30° tipped (either way).
TEST(Events, AFallIsMoreThanFiveCentimetresDownAndATipMoreThanThirtyDegrees) {
  const Configuration before = pile();
  Outcome o = left_as_it_was(before);
  o.child.poses[0].position.z() -= 0.049;             // not a fall
  o.child.poses[1].orientation = turned_about_x(29);  // not a tip
  o.child.poses[2].position.z() += 0.2;               // lifted, not fallen
  EXPECT_EQ(count_events(before, o), 0);
  o.child.poses[0].position.z() -= 0.002;  // 5.1 cm
  o.child.poses[1].orientation = turned_about_x(-31);
  EXPECT_EQ(count_events(before, o), 2);
}

// An object that fell and tipped is one event; one dropped out of the workspace is one more.
TEST(Events, EachObjectCountsOnceAndADropCounts) {
  const Configuration before = pile();
  Outcome o = left_as_it_was(before);
  o.child.poses[0].position.z() -= 0.3;
  o.child.poses[0].orientation = turned_about_x(90);
  o.dropped.push_back({2, 0.5, 2.0, o.child.poses[2]});
  o.child = without(o.child, 2);
  EXPECT_EQ(count_events(before, o), 2);
}

}  // namespace
}  // namespace sda
