// Tests common/farm/control_plane.h on a real LCM bus (memq://): the domain messages go over the
// wire and come back as they were, and the wire's own ways of saying "none" and "infinite"
// (negative numbers, role and status codes) become empty and infinity on the way in.
#include "common/farm/control_plane.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/farm/wire.h"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace sda {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Publishes `sent` and returns what the subscription delivers.
template <class Message, class Subscribe>
Message round_trip(const Message& sent, Subscribe subscribe) {
  LcmBus bus("memq://");
  std::optional<Message> received;
  subscribe(bus, [&](const Message& m) { received = m; });
  publish(bus, sent);
  for (int i = 0; i < 50 && !received; ++i) bus.handle(20);
  EXPECT_TRUE(received.has_value());
  return received.value_or(Message{});
}

TEST(ControlPlane, AHeartbeatAndABoundComeBackAsSent) {
  Heartbeat h;
  h.header = {"lab", "", 4, 1700000000000000};
  h.sender_id = "host:12:worker";
  h.role = SenderRole::worker;
  h.threads = 8;
  h.busy = 3;
  h.refused = 2;
  h.engine = "mujoco";
  h.jobs = 120;
  const Heartbeat got = round_trip(h, on_heartbeat);
  EXPECT_EQ(got.header.utime, h.header.utime);
  EXPECT_EQ(got.header.farm_id, "lab");
  EXPECT_EQ(got.header.seq, 4);
  EXPECT_EQ(got.role, SenderRole::worker);
  EXPECT_EQ(got.threads, 8);
  EXPECT_EQ(got.jobs, 120);
  EXPECT_EQ(got.engine, "mujoco");

  Bound none;  // no K-th best yet, no best
  none.header.plan_id = "p";
  none.top_k = 2;
  const Bound got_none = round_trip(none, on_bound);
  EXPECT_FALSE(got_none.limit.has_value());
  EXPECT_FALSE(got_none.best.has_value());
  Bound some = none;
  some.limit = 5.5;
  some.best = 5.0;
  const Bound got_some = round_trip(some, on_bound);
  EXPECT_EQ(got_some.limit, 5.5);
  EXPECT_EQ(got_some.best, 5.0);
}

TEST(ControlPlane, NoSequenceYetAndAnInfiniteBoundStayApart) {
  Progress running;  // no sequence yet, a finite bound
  running.header.plan_id = "p";
  running.lower_bound = 4.0;
  running.simulated = 40;
  const Progress got = round_trip(running, on_progress);
  EXPECT_FALSE(got.best_cost.has_value());
  EXPECT_EQ(got.lower_bound, 4.0);
  EXPECT_EQ(got.simulated, 40);

  PlanSummary none;  // the search ended: no finite order exists
  none.status = PlanStatus::optimal;
  none.lower_bound = kInfinity;
  const PlanSummary got_none = round_trip(none, on_plan_summary);
  EXPECT_FALSE(got_none.cost.has_value());
  EXPECT_EQ(got_none.lower_bound, kInfinity);
  EXPECT_EQ(got_none.status, PlanStatus::optimal);
  EXPECT_TRUE(got_none.steps.empty());

  PlanSummary plan;
  plan.steps = {{"top", 1, 1.25}, {"bottom", 0, 0}};
  plan.cost = 1.25;
  plan.status = PlanStatus::gap_reached;
  plan.lower_bound = 1.0;
  const PlanSummary got_plan = round_trip(plan, on_plan_summary);
  ASSERT_EQ(got_plan.steps.size(), 2u);
  EXPECT_EQ(got_plan.steps[0].object_name, "top");
  EXPECT_EQ(got_plan.steps[0].object, 1);
  EXPECT_EQ(got_plan.steps[0].cost, 1.25);
  EXPECT_EQ(got_plan.cost, 1.25);
  EXPECT_EQ(got_plan.status, PlanStatus::gap_reached);
}

TEST(ControlPlane, WhatTheWireSaysInItsOwnCodesIsReadAsTheDomainMeansIt) {
  progress_t p{};
  p.best_cost = -1;    // "while no sequence is complete"
  p.lower_bound = -1;  // "when infinite"
  const std::optional<Progress> progress = decode_progress(encode(p), kProgressChannel);
  ASSERT_TRUE(progress);
  EXPECT_FALSE(progress->best_cost.has_value());
  EXPECT_EQ(progress->lower_bound, kInfinity);

  heartbeat_t h{};
  h.role = 7;  // a role this build does not know
  const std::optional<Heartbeat> heartbeat = decode_heartbeat(encode(h), kHeartbeatChannel);
  ASSERT_TRUE(heartbeat);
  EXPECT_FALSE(heartbeat->role.has_value());

  plan_summary_t s{};
  s.status = "finished somehow";
  s.cost = -1;
  const std::optional<PlanSummary> summary = decode_plan_summary(encode(s), kPlanChannel);
  ASSERT_TRUE(summary);
  EXPECT_FALSE(summary->status.has_value());
  EXPECT_FALSE(summary->cost.has_value());

  // Bytes that are not one message: nothing.
  std::vector<std::uint8_t> cut = encode(s);
  cut.resize(cut.size() / 2);
  EXPECT_FALSE(decode_plan_summary(cut, kPlanChannel));
  EXPECT_FALSE(decode_heartbeat({1, 2, 3}, kHeartbeatChannel));
}

TEST(ControlPlane, ACacheEntryWhoseActiveObjectIsNotInItsConfigurationIsNoEntry) {
  Configuration c;
  c.objects = {0, 1};
  c.poses = {Pose{}, Pose{}};
  Outcome o;
  o.status = OutcomeStatus::ok;
  o.child.objects = {0};
  o.child.poses = {Pose{}};
  o.worker = "host:1:worker";
  CacheEntry sent{{"sda", "p", 3, 1}, "hash", c, 1, o};
  LcmBus bus("memq://");
  std::vector<std::uint8_t> bytes;
  bus.subscribe<cache_entry_t>(kCacheChannel, [&](const cache_entry_t& m) { bytes = encode(m); });
  publish(bus, sent);
  for (int i = 0; i < 50 && bytes.empty(); ++i) bus.handle(20);
  const std::optional<CacheEntry> got = decode_cache_entry(bytes, kCacheChannel);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->scene_hash, "hash");
  EXPECT_EQ(got->active, 1);
  EXPECT_EQ(got->configuration.objects, c.objects);
  EXPECT_EQ(got->outcome.child.objects, o.child.objects);
  EXPECT_EQ(got->outcome.worker, "host:1:worker");

  cache_entry_t wire = decode<cache_entry_t>(bytes.data(), bytes.size(), "test");
  wire.active = 5;  // not one of objects 0 and 1
  EXPECT_FALSE(decode_cache_entry(encode(wire), kCacheChannel));
}

}  // namespace
}  // namespace sda
