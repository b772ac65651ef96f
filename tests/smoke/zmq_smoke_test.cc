// Smoke test: a ZeroMQ ROUTER/DEALER round trip over inproc:// (the farm's work plane shape).
#include <gtest/gtest.h>

#include <zmq.hpp>

namespace {

TEST(ZmqSmoke, RouterDealerRoundTripOverInproc) {
  zmq::context_t context;
  zmq::socket_t router(context, zmq::socket_type::router);
  router.bind("inproc://smoke");
  zmq::socket_t dealer(context, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::routing_id, "worker-1");
  dealer.connect("inproc://smoke");

  ASSERT_TRUE(dealer.send(zmq::str_buffer("ready"), zmq::send_flags::none));
  zmq::message_t identity, request;
  router.set(zmq::sockopt::rcvtimeo, 2000);
  ASSERT_TRUE(router.recv(identity));
  ASSERT_TRUE(router.recv(request));
  EXPECT_EQ(identity.to_string(), "worker-1");
  EXPECT_EQ(request.to_string(), "ready");

  ASSERT_TRUE(router.send(identity, zmq::send_flags::sndmore));
  ASSERT_TRUE(router.send(zmq::str_buffer("job-1"), zmq::send_flags::none));
  zmq::message_t reply;
  dealer.set(zmq::sockopt::rcvtimeo, 2000);
  ASSERT_TRUE(dealer.recv(reply));
  EXPECT_EQ(reply.to_string(), "job-1");
}

}  // namespace
