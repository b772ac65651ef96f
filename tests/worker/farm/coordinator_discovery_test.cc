// Tests worker/farm/coordinator_discovery.h: which coordinator a worker works for, from the
// heartbeats it heard, on a clock the test sets.
#include "worker/farm/coordinator_discovery.h"

#include <gtest/gtest.h>

namespace sda {
namespace {

using namespace std::chrono_literals;
const CoordinatorDiscovery::Clock::time_point t0{};

TEST(CoordinatorDiscovery, AWorkerStaysWithItsCoordinatorWhileItIsHeard) {
  CoordinatorDiscovery d(5.0);
  EXPECT_EQ(d.next("", t0), std::nullopt) << "nothing heard: nowhere to go";
  d.heard("tcp://a:1", t0);
  EXPECT_EQ(d.next("", t0 + 1s), "tcp://a:1");
  d.heard("tcp://b:1", t0 + 2s);
  EXPECT_EQ(d.next("tcp://a:1", t0 + 4s), std::nullopt) << "a is heard 4 s ago, within the 5 s of silence";
}

TEST(CoordinatorDiscovery, WhenItFallsSilentTheMostRecentlyHeardLiveOneIsNext) {
  CoordinatorDiscovery d(5.0);
  d.heard("tcp://a:1", t0);
  d.heard("tcp://c:1", t0 + 1s);
  d.heard("tcp://b:1", t0 + 3s);  // heard last, though not last in endpoint order
  EXPECT_EQ(d.next("tcp://a:1", t0 + 5s), "tcp://b:1");
  // c falls silent at 6 s and b at 8 s: after that, with nothing alive, stay where you are.
  EXPECT_EQ(d.next("tcp://a:1", t0 + 7s), "tcp://b:1");
  EXPECT_EQ(d.next("tcp://a:1", t0 + 8s), std::nullopt);
  // A heartbeat heard late (out of order) does not move the last one back.
  d.heard("tcp://b:1", t0 + 1s);
  EXPECT_EQ(d.next("tcp://a:1", t0 + 7s), "tcp://b:1");
}

TEST(CoordinatorDiscovery, ARefusedEndpointIsNeverChosenAgain) {
  CoordinatorDiscovery d(5.0);
  d.heard("x", t0);
  EXPECT_EQ(d.next("", t0), "x");
  d.refuse("x");
  EXPECT_EQ(d.next("", t0), std::nullopt);
  d.heard("x", t0 + 1s);  // its coordinator keeps announcing it
  d.heard("", t0 + 1s);   // and an empty endpoint is no endpoint
  EXPECT_EQ(d.next("", t0 + 1s), std::nullopt);
}

}  // namespace
}  // namespace sda
