// Tests common/farm/service_plane.h on a real LCM bus (memq://): requests and replies arrive as
// sent, and a request that does not validate arrives as an error naming its field, with the ids
// to answer it by.
#include "common/farm/service_plane.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/farm/lcm_bus.h"
#include "common/farm/wire.h"
#include "sda/plan_reply_t.hpp"
#include "sda/plan_request_t.hpp"

namespace sda {
namespace {

using ::testing::HasSubstr;

// Handles until `done` or 200 rounds of 10 ms.
template <class Done>
void pump(LcmBus& bus, Done done) {
  for (int i = 0; i < 200 && !done(); ++i) bus.handle(10);
}

PlanRequest a_request() {
  PlanRequest r;
  r.header = {"sda", "client/7", 7, 1234};
  r.client_id = "client";
  r.scene_hash = "00ab";
  r.perceived = {{"top", Pose{}}, {"bottom", Pose{}}};
  r.perceived[0].second.position = {0.1, 0.2, 0.3};
  r.settle = false;
  r.policy = "sda-depth2";
  r.time_limit = 4;
  r.gap = 0.05;
  r.engine = "mujoco";
  return r;
}

TEST(ServicePlane, ARequestArrivesAsSent) {
  LcmBus bus("memq://");
  std::optional<ArrivedRequest> got;
  on_request(bus, [&](const ArrivedRequest& a) { got = a; });
  PlanRequest sent = a_request();
  sent.scene = SceneBundle{"s.yaml", "name: s\n", {{"m.obj", "v 0 0 0\n"}}, "00ab"};
  publish(bus, sent);
  pump(bus, [&] { return got.has_value(); });
  ASSERT_TRUE(got);
  ASSERT_TRUE(got->request) << got->error;
  const PlanRequest& r = *got->request;
  EXPECT_EQ(r.header.plan_id, "client/7");
  EXPECT_EQ(r.client_id, "client");
  ASSERT_TRUE(r.scene);
  EXPECT_EQ(r.scene->yaml, "name: s\n");
  ASSERT_EQ(r.scene->files.size(), 1u);
  EXPECT_EQ(r.scene->files[0].second, "v 0 0 0\n");
  ASSERT_EQ(r.perceived.size(), 2u);
  EXPECT_EQ(r.perceived[0].first, "top");
  EXPECT_EQ(r.perceived[0].second.position.z(), 0.3);
  EXPECT_FALSE(r.settle);
  EXPECT_EQ(r.policy, "sda-depth2");
  EXPECT_EQ(r.time_limit, 4);
  EXPECT_EQ(r.gap, 0.05);
  EXPECT_EQ(r.engine, "mujoco");
}

// Each hostile request arrives as an error naming what is wrong, with its id, never as a request.
TEST(ServicePlane, ARequestThatDoesNotValidateArrivesAsAnErrorNamingTheField) {
  struct Case {
    const char* name;
    std::function<void(plan_request_t&)> spoil;
    const char* error;
  };
  const std::vector<Case> cases = {
      {"an object named twice", [](plan_request_t& m) { m.object_names[1] = m.object_names[0]; }, "named twice"},
      {"a pose that is not a rotation",
       [](plan_request_t& m) {
         for (double& q : m.poses[0].orientation) q = 0;
       },
       "poses[0] is not finite or not a rotation"},
      {"a position that is not finite", [](plan_request_t& m) { m.poses[1].position[0] = NAN; }, "poses[1]"},
      {"files without the scene",
       [](plan_request_t& m) {
         m.num_files = 1;
         m.files.resize(1);
       },
       "files come with scene_yaml"},
      {"no scene hash", [](plan_request_t& m) { m.scene_hash = ""; }, "scene_hash"},
      {"a negative time limit", [](plan_request_t& m) { m.time_limit = -1; }, "time_limit"},
      {"settle neither 0 nor 1", [](plan_request_t& m) { m.settle = 5; }, "settle must be 0 or 1"},
      {"a name longer than 256 bytes", [](plan_request_t& m) { m.object_names[0] = std::string(300, 'x'); },
       "object_names[0] is 300 bytes long"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    LcmBus bus("memq://");
    std::optional<ArrivedRequest> got;
    on_request(bus, [&](const ArrivedRequest& a) { got = a; });
    PlanRequest good = a_request();
    // Built by hand as the wire has it, then spoiled the way a bad client would.
    plan_request_t m{};
    stamp(m, good.header);
    m.client_id = good.client_id;
    m.scene_hash = good.scene_hash;
    m.num_files = 0;
    m.num_poses = 2;
    m.object_names = {"top", "bottom"};
    m.poses = {to_wire(Pose{}), to_wire(Pose{})};
    m.settle = 1;
    m.policy = "sda";
    m.time_limit = 0;
    m.gap = -1;
    c.spoil(m);
    bus.publish(kRequestChannel, m);
    pump(bus, [&] { return got.has_value(); });
    ASSERT_TRUE(got);
    EXPECT_FALSE(got->request);
    EXPECT_THAT(got->error, HasSubstr(c.error));
    EXPECT_EQ(got->header.plan_id, "client/7");
    EXPECT_EQ(got->client_id, "client");
  }
}

TEST(ServicePlane, AReplyKeepsACostThatCannotBeDoneApartFromOneNotSimulated) {
  LcmBus bus("memq://");
  std::optional<PlanReply> got;
  on_reply(bus, [&](const PlanReply& r) { got = r; });
  PlanReply sent;
  sent.header = {"sda", "client/7", 3, 99};
  sent.client_id = "client";
  sent.status = PlanReply::Status::planned;
  sent.choices = {{"a", 1.5, "access"}, {"b", INFINITY, "top"}, {"c", NAN, ""}};
  sent.order = {{"a", 1.5}, {"c", NAN}, {"b", 0}};
  sent.plan_status = PlanStatus::time_limit;
  sent.lower_bound = 1.25;
  sent.gap = INFINITY;
  sent.left = {{"b", "gripper_blocked", "250 N"}};
  sent.simulations = 12;
  sent.reused = 5;
  publish(bus, sent);
  pump(bus, [&] { return got.has_value(); });
  ASSERT_TRUE(got);
  EXPECT_EQ(got->status, PlanReply::Status::planned);
  ASSERT_EQ(got->choices.size(), 3u);
  EXPECT_EQ(got->choices[0].predicted, 1.5);
  EXPECT_EQ(got->choices[0].grasp, "access");
  EXPECT_EQ(got->choices[1].predicted, INFINITY);
  EXPECT_TRUE(std::isnan(got->choices[2].predicted));
  ASSERT_EQ(got->order.size(), 3u);
  EXPECT_TRUE(std::isnan(got->order[1].cost));
  EXPECT_EQ(got->plan_status, PlanStatus::time_limit);
  EXPECT_EQ(got->lower_bound, 1.25);
  EXPECT_EQ(got->gap, INFINITY);  // with a search: no whole order known
  ASSERT_EQ(got->left.size(), 1u);
  EXPECT_EQ(got->left[0].status, "gripper_blocked");
  EXPECT_EQ(got->reused, 5);
}

TEST(ServicePlane, AReplyOfAStatusThisBuildDoesNotKnowIsCountedAndNeverHandled) {
  LcmBus bus("memq://");
  int handled = 0;
  on_reply(bus, [&](const PlanReply&) { ++handled; });
  plan_reply_t m{};
  m.status = "maybe";
  bus.publish(kReplyChannel, m);
  pump(bus, [&] { return bus.malformed() > 0; });
  EXPECT_EQ(handled, 0);
  EXPECT_EQ(bus.malformed(), 1);
}

}  // namespace
}  // namespace sda
