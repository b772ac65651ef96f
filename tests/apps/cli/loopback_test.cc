// Tests apps/cli/loopback.h: which endpoints and LCM URLs reach no other host, what decides
// whether a farm without a key warns. The multicast route itself is tested where a network
// namespace can set it (tests/apps/farm_hardening_test.sh).
#include "apps/cli/loopback.h"

#include <gtest/gtest.h>

namespace sda::cli {
namespace {

TEST(Loopback, EndpointsOnThisHostOnly) {
  for (const char* local : {"inproc://jobs", "ipc:///tmp/sda.sock", "memq://", "tcp://127.0.0.1:5555",
                            "tcp://127.3.4.5:1", "tcp://localhost:5555", "tcp://[::1]:5555"})
    EXPECT_TRUE(is_loopback(local)) << local;
  for (const char* remote : {"tcp://10.0.0.2:5555", "tcp://*:5555", "tcp://0.0.0.0:5555", "tcp://lab-host:5555",
                             "tcp://128.0.0.1:5555", "udpm://239.255.76.67:7667", ""})
    EXPECT_FALSE(is_loopback(remote)) << remote;
  // A prefix only counts at the start: a host named after loopback is not loopback.
  EXPECT_FALSE(is_loopback("tcp://localhost.example.com:5555"));
}

TEST(Loopback, LcmUrlsThatNoOtherHostHears) {
  EXPECT_TRUE(lcm_heard_only_here("memq://"));
  EXPECT_TRUE(lcm_heard_only_here("file:///tmp/run.lcmlog?mode=w"));
  EXPECT_FALSE(lcm_heard_only_here("tcpq://lab-server:7700"));   // a server somewhere
  EXPECT_FALSE(lcm_heard_only_here("udpm://not-a-group:7667"));  // no address: no route to judge
  EXPECT_FALSE(lcm_heard_only_here(""));
}

}  // namespace
}  // namespace sda::cli
