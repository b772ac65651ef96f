// Smoke test: an lcm-gen type makes a round trip through LCM's memq:// provider.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <sda/heartbeat_t.hpp>

namespace {

TEST(LcmSmoke, HeartbeatRoundTripOverMemq) {
  lcm::LCM lcm("memq://");  // in-process only: nothing reaches a network
  ASSERT_TRUE(lcm.good());
  sda::heartbeat_t received{};
  int count = 0;
  struct Handler {
    sda::heartbeat_t* out;
    int* count;
    void on(const lcm::ReceiveBuffer*, const std::string&, const sda::heartbeat_t* msg) {
      *out = *msg;
      ++*count;
    }
  } handler{&received, &count};
  lcm.subscribe("SDA_HEARTBEAT", &Handler::on, &handler);

  sda::heartbeat_t sent{};
  sent.utime = 1234567;
  sent.farm_id = "farm-a";
  sent.plan_id = "plan-1";
  sent.seq = 7;
  sent.sender_id = "host:42:coordinator";
  sent.role = sda::heartbeat_t::ROLE_COORDINATOR;
  sent.work_endpoint = "tcp://127.0.0.1:5555";
  sent.threads = 0;
  sent.busy = 3;
  ASSERT_EQ(lcm.publish("SDA_HEARTBEAT", &sent), 0);
  ASSERT_GT(lcm.handleTimeout(1000), 0) << "memq delivered nothing within 1 s";

  EXPECT_EQ(count, 1);
  EXPECT_EQ(received.utime, sent.utime);
  EXPECT_EQ(received.farm_id, "farm-a");
  EXPECT_EQ(received.seq, 7);
  EXPECT_EQ(received.role, sda::heartbeat_t::ROLE_COORDINATOR);
  EXPECT_EQ(received.work_endpoint, sent.work_endpoint);
  EXPECT_EQ(received.busy, 3);
}

TEST(LcmSmoke, DecodeRejectsATruncatedBuffer) {
  sda::heartbeat_t msg{};
  msg.farm_id = "farm-a";
  std::vector<uint8_t> buf(msg.getEncodedSize());
  ASSERT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  sda::heartbeat_t out{};
  EXPECT_LT(out.decode(buf.data(), 0, static_cast<int>(buf.size()) - 3), 0);
}

}  // namespace
