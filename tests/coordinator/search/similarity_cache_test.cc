// Tests coordinator/search/similarity_cache.h: its tolerance, and which configurations share an
// outcome.
#include "coordinator/search/similarity_cache.h"

#include <gtest/gtest.h>

#include "common/geometry/pose.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

// Three objects on the lattice, object 1 moved by `dx` along x and turned by `yaw` about z.
Configuration moved(double dx, double yaw) {
  Configuration c = synthetic_configuration(3);
  c.poses[1].position.x() += dx;
  c.poses[1].orientation = c.poses[1].orientation * quaternion_from_rpy({0, 0, yaw});
  return c;
}

TEST(SimilarityCache, TheToleranceIsFiveMillimetresAndTwoDegrees) {
  // The defaults (similarity_cache.h): 5 mm and 2° (0.035 rad). Probed on either side of each.
  SimilarityCache cache;
  Outcome o;
  cache.store(moved(0, 0), 1, o);
  EXPECT_NE(cache.find(moved(0.0049, 0), 1), nullptr);
  EXPECT_EQ(cache.find(moved(0.0051, 0), 1), nullptr);
  EXPECT_NE(cache.find(moved(-0.0049, 0), 1), nullptr);
  EXPECT_NE(cache.find(moved(0, deg_to_rad(1.9)), 1), nullptr);
  EXPECT_EQ(cache.find(moved(0, deg_to_rad(2.1)), 1), nullptr);  // rejected on the angle alone
  EXPECT_EQ(cache.find(moved(0, deg_to_rad(180)), 1), nullptr);
  EXPECT_EQ(cache.find(moved(0.0049, deg_to_rad(2.1)), 1), nullptr);
}

TEST(SimilarityCache, StoringASimilarConfigurationReplacesItsEntry) {
  SimilarityCache cache;
  Outcome first, second;
  first.costs.swept_volume = 1.5;
  second.costs.swept_volume = 2.5;
  cache.store(moved(0, 0), 1, first);
  cache.store(moved(0.002, 0), 1, second);  // similar: replaces
  EXPECT_EQ(cache.size(), 1u);
  ASSERT_NE(cache.find(moved(0, 0), 1), nullptr);
  EXPECT_EQ(cache.find(moved(0, 0), 1)->costs.swept_volume, 2.5);
  cache.store(moved(0.02, 0), 1, first);  // 2 cm away: a second entry
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.find(moved(0.02, 0), 1)->costs.swept_volume, 1.5);
  EXPECT_EQ(cache.find(moved(0, 0), 1)->costs.swept_volume, 2.5);
}

TEST(SimilarityCache, SimilarConfigurationsShareOutcomes) {
  Configuration a = synthetic_configuration(3), b = a, far = a, other = a;
  b.poses[1].position.x() += 0.001;  // 1 mm: within the 5 mm tolerance
  b.poses[2].orientation = quaternion_from_rpy({0, 0, deg_to_rad(1)});
  far.poses[1].position.x() += 0.02;
  other.objects = {0, 1, 3};
  SimilarityCache cache;
  Outcome o;
  o.costs.swept_volume = 1.5;
  cache.store(a, 1, o);
  ASSERT_NE(cache.find(b, 1), nullptr);
  EXPECT_EQ(cache.find(b, 1)->costs.swept_volume, 1.5);
  EXPECT_EQ(cache.find(b, 2), nullptr);      // another active object
  EXPECT_EQ(cache.find(far, 1), nullptr);    // 2 cm away
  EXPECT_EQ(cache.find(other, 1), nullptr);  // other objects
}

}  // namespace
}  // namespace sda
