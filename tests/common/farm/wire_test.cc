// Tests common/farm/wire.h: jobs and outcomes survive the wire, and malformed messages are refused.
#include "common/farm/wire.h"
#include "sda/bound_t.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace sda {
namespace {

using ::testing::HasSubstr;

Configuration two_objects() {
  Configuration c;
  c.objects = {1, 4};
  c.poses.resize(2);
  c.poses[0].position = {0.1, 0.2, 0.3};
  c.poses[1].orientation = quaternion_from_rpy({0.1, 0.2, 0.3});
  return c;
}

// Same objects, and every pose the same to the last bit: the wire carries doubles as they are.
void expect_same_poses(const std::vector<Pose>& back, const std::vector<Pose>& sent) {
  ASSERT_EQ(back.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(back[i].position, sent[i].position) << "pose " << i;
    EXPECT_EQ(back[i].orientation.coeffs(), sent[i].orientation.coeffs()) << "pose " << i;
  }
}

void expect_same_configuration(const Configuration& back, const Configuration& sent) {
  EXPECT_EQ(back.objects, sent.objects);
  expect_same_poses(back.poses, sent.poses);
}

TEST(Wire, JobRoundTripThroughBytes) {
  Job job;
  job.id = 42;
  job.configuration = two_objects();
  job.active = 4;
  job.cost = CostKind::path_length;
  job.budget = 1.25;
  job.budget_offset = 2.5;
  job.live_bounds = false;  // the default is true
  job.priority = 3;
  job.weights = {1, 2, 3, 4, 5, 6};  // not the paper's default
  job.record_trajectories = true;    // the default is false
  job.sampling.samples = 4;
  job.sampling.noise = {0.003, 0.01};
  job.sampling.seed = 0xfeedfacecafebeefULL;  // above 2^63: travels as int64 and back
  job.sampling.statistic = SampleStatistic::quantile;
  job.sampling.quantile = 0.75;
  job.engine = EngineKind::mujoco;  // the default is simbody
  job.drops = DropPolicy::finite;   // the default is infinite
  job.context.objects = {0, 6};     // another pile's objects, around the configuration's 1 and 4
  job.context.poses.resize(2);
  job.context.poses[0].position = {0.5, -1, 0.25};
  job.context.poses[1].orientation = quaternion_from_rpy({0, 0, 3});
  const WireHeader header{"farm", "plan", 7, 123};
  const auto bytes = encode(to_wire(job, header, "abc"));
  const job_t message = decode<job_t>(bytes.data(), bytes.size(), "job");
  EXPECT_EQ(message.farm_id, "farm");
  EXPECT_EQ(message.scene_hash, "abc");
  const Job back = from_wire(message);
  EXPECT_EQ(back.id, 42);
  EXPECT_EQ(back.active, 4);
  EXPECT_EQ(back.cost, CostKind::path_length);
  EXPECT_EQ(back.budget, 1.25);
  EXPECT_EQ(back.budget_offset, 2.5);
  EXPECT_FALSE(back.live_bounds);
  EXPECT_EQ(back.priority, 3);
  EXPECT_EQ(back.weights, job.weights);
  EXPECT_TRUE(back.record_trajectories);
  EXPECT_EQ(back.sampling.samples, 4);
  EXPECT_EQ(back.sampling.noise.position, 0.003);
  EXPECT_EQ(back.sampling.noise.rotation, 0.01);
  EXPECT_EQ(back.sampling.seed, 0xfeedfacecafebeefULL);
  EXPECT_EQ(back.sampling.statistic, SampleStatistic::quantile);
  EXPECT_EQ(back.sampling.quantile, 0.75);
  EXPECT_EQ(back.engine, EngineKind::mujoco);
  EXPECT_EQ(back.drops, DropPolicy::finite);
  expect_same_configuration(back.configuration, job.configuration);
  expect_same_configuration(back.context, job.context);
}

TEST(Wire, UnitQuaternionsCrossToTheBitAndDriftedOnesAreNormalized) {
  // A farm's plan equals the embedded one's to the bit only if poses do: normalizing a unit
  // quaternion again can move its last bits (it did for a tilted panel, costs off by 1e-7).
  Configuration c;
  for (int i = 0; i < 200; ++i) {
    c.objects.push_back(i);
    c.poses.push_back({{0, 0, 0}, quaternion_from_rpy({0.013 * i, -0.007 * i, 0.029 * i})});
  }
  expect_same_poses(from_wire(to_wire(c), "c").poses, c.poses);
  configuration_t drifted = to_wire(c);
  drifted.poses[0].orientation[0] *= 1.001;  // a sender's arithmetic, not a rotation's
  const Eigen::Quaterniond back = from_wire(drifted, "c").poses[0].orientation;
  EXPECT_NEAR(back.norm(), 1, 1e-15);
}

TEST(Wire, AJobWhoseContextRepeatsAnObjectOfItsConfigurationIsRefused) {
  // The context is what is left out of the simulation: an object in both would be simulated and
  // planned around at once.
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  job.context = two_objects();
  job.context.objects[1] = 5;  // 1 is in both
  try {
    from_wire(to_wire(job, {}, ""));
    ADD_FAILURE() << "a context sharing an object with the configuration was accepted";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("object 1 is in both the configuration and the context"), std::string::npos)
        << e.what();
  }
}

TEST(Wire, AJobForAnUnknownEngineIsRefused) {
  // A worker must not simulate a job on an engine the plan did not choose.
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  job_t message = to_wire(job, {}, "");
  message.engine = "bullet";
  try {
    from_wire(message);
    ADD_FAILURE() << "an unknown engine was accepted";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown engine 'bullet'"), std::string::npos) << e.what();
  }
}

TEST(Wire, InfiniteBudgetTravelsAsNone) {
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  EXPECT_LT(to_wire(job, {}, "").budget, 0);
  EXPECT_TRUE(std::isinf(from_wire(to_wire(job, {}, "")).budget));
}

TEST(Wire, EveryOutcomeStatusCrosses) {
  for (const OutcomeStatus status :
       {OutcomeStatus::ok, OutcomeStatus::exceeds_budget, OutcomeStatus::active_moved, OutcomeStatus::out_of_workspace,
        OutcomeStatus::planning_failure, OutcomeStatus::unstable_start, OutcomeStatus::simulation_failed,
        OutcomeStatus::gripper_blocked}) {
    Outcome o;
    o.status = status;
    o.child = two_objects();
    const auto bytes = encode(to_wire(o, {}, "host:1:worker"));
    EXPECT_EQ(from_wire(decode<outcome_t>(bytes.data(), bytes.size(), "outcome")).status, status) << to_string(status);
  }
}

TEST(Wire, AGraspAttemptWithAnUnknownStatusIsRefused) {
  Outcome o;
  o.child = two_objects();
  o.attempts = {{"access", OutcomeStatus::gripper_blocked, "", 0.5}};
  outcome_t m = to_wire(o, {}, "host:1:worker");
  m.attempt_statuses[0] = 42;
  const auto bytes = encode(m);
  try {
    from_wire(decode<outcome_t>(bytes.data(), bytes.size(), "outcome"));
    FAIL() << "an unknown attempt status was accepted";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp attempt 0 has unknown status 42"), std::string::npos) << e.what();
  }
}

TEST(Wire, OutcomeRoundTrip) {
  Outcome o;
  o.job_id = 9;
  o.status = OutcomeStatus::out_of_workspace;
  o.costs = {0.1, 0.2, 1.5, 1.7};
  o.child = two_objects();
  o.grasp = "top";
  o.message = "'can' left the workspace";
  o.stats = {6.5, 1.2, 3000};
  o.grasp_time = 1.25;
  o.release_time = 4.5;
  o.trajectories = {{1, two_objects().poses}};
  o.attempts = {{"access", OutcomeStatus::gripper_blocked, "the gripper was blocked: 394 N on it", 0.62},
                {"access rolled 90°", OutcomeStatus::simulation_failed, "the integrator stalled", 1.5}};
  const auto bytes = encode(to_wire(o, {}, "host:1:worker"));
  const Outcome back = from_wire(decode<outcome_t>(bytes.data(), bytes.size(), "outcome"));
  ASSERT_EQ(back.attempts.size(), 2u);
  EXPECT_EQ(back.attempts[1].grasp, "access rolled 90°");
  EXPECT_EQ(back.attempts[1].status, OutcomeStatus::simulation_failed);
  EXPECT_EQ(back.attempts[0].message, o.attempts[0].message);
  EXPECT_EQ(back.attempts[0].wall_time, 0.62);
  EXPECT_EQ(back.job_id, 9);
  EXPECT_EQ(back.status, OutcomeStatus::out_of_workspace);
  EXPECT_EQ(back.costs.pose_shift, 0.1);
  EXPECT_EQ(back.costs.path_length, 0.2);
  EXPECT_EQ(back.costs.swept_volume, 1.5);
  EXPECT_EQ(back.costs.weighted_swept_volume, 1.7);
  expect_same_configuration(back.child, o.child);
  EXPECT_EQ(back.grasp, "top");
  EXPECT_EQ(back.grasp_time, 1.25);
  EXPECT_EQ(back.release_time, 4.5);
  EXPECT_EQ(back.message, o.message);
  EXPECT_EQ(back.stats.simulated_time, 6.5);
  EXPECT_EQ(back.stats.wall_time, 1.2);
  EXPECT_EQ(back.stats.steps, 3000);
  EXPECT_EQ(back.worker, "host:1:worker");
  // Trajectories stay with the worker (docs/farm.md): a farm's outcomes carry costs, not motion.
  EXPECT_TRUE(back.trajectories.empty());
}

TEST(Wire, FallenObjectsCrossWithTheirCostsAndImpossibleOnesAreRefused) {
  Outcome o;
  o.job_id = 5;
  o.child = two_objects();
  o.dropped = {{7, 0.85, 4.25, {{-0.61, 0.2, 0.3}, quaternion_from_rpy({0.4, 0, 0})}}, {9, 0, 2, {}}};
  const auto round_trip = [](const outcome_t& m) {
    const auto bytes = encode(m);
    return from_wire(decode<outcome_t>(bytes.data(), bytes.size(), "outcome"));
  };
  const Outcome back = round_trip(to_wire(o, {}, "w"));
  ASSERT_EQ(back.dropped.size(), 2u);
  EXPECT_EQ(back.dropped[0].object, 7);
  EXPECT_EQ(back.dropped[0].fall_height, 0.85);
  EXPECT_EQ(back.dropped[1].cost, 2);
  expect_same_poses({back.dropped[0].left_at}, {o.dropped[0].left_at});  // the pile certificate reads it
  outcome_t nowhere = to_wire(o, {}, "w");
  nowhere.dropped_left_at[1].position[2] = std::nan("");
  EXPECT_EQ(back.cost(CostKind::weighted_swept_volume), o.costs.weighted_swept_volume + 6.25);
  // A fall costs at least 1 (the bound counts on it), from a height that is a height, and only
  // on a step that was carried out.
  const auto refused = [&](const outcome_t& m, const std::string& why) {
    EXPECT_THAT([&] { round_trip(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr(why)));
  };
  outcome_t cheap = to_wire(o, {}, "w");
  cheap.dropped_costs[0] = 0.5;
  refused(cheap, "dropped object 0 has a cost below 1");
  outcome_t deep = to_wire(o, {}, "w");
  deep.dropped_fall_heights[1] = -1;
  refused(deep, "dropped object 1 has a cost below 1 or a fall height that is negative");
  outcome_t nan = to_wire(o, {}, "w");
  nan.dropped_costs[1] = std::nan("");
  refused(nan, "dropped object 1");
  refused(nowhere, "where dropped object 1 left is not finite");
  o.status = OutcomeStatus::gripper_blocked;
  refused(to_wire(o, {}, "w"), "drops on a step that is not ok");
}

TEST(Wire, AJobWithAnUnknownDropPolicyIsRefused) {
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  job_t m = to_wire(job, {}, "abc");
  m.drops = 7;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("unknown drop policy 7")));
}

TEST(Wire, TruncatedOrGarbageBytesAreRefused) {
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  auto bytes = encode(to_wire(job, {}, ""));
  EXPECT_THROW(decode<job_t>(bytes.data(), bytes.size() - 1, "job"), WireError);
  const std::vector<std::uint8_t> garbage(100, 0xab);
  EXPECT_THROW(decode<job_t>(garbage.data(), garbage.size(), "job"), WireError);
  bytes.push_back(0);  // one byte too many is not one message either
  EXPECT_THROW(decode<job_t>(bytes.data(), bytes.size(), "job"), WireError);
}

TEST(Wire, AStringOfLengthZeroIsMalformedNotACrash) {
  // LCM writes a string as its length including the terminating NUL, so 0 is impossible; the
  // generated decoder then asks std::string for SIZE_MAX bytes and throws std::length_error,
  // which used to end a worker (issue 14). It must be a WireError, which receivers count.
  bound_t bound;
  bound.farm_id = "sda";
  bound.plan_id = "p";
  auto bytes = encode(bound);
  // 8 bytes of fingerprint, 8 of utime, then farm_id's int32 length (big-endian).
  ASSERT_EQ(bytes[19], 4);  // "sda" + NUL
  bytes[19] = 0;
  EXPECT_THAT([&] { decode<bound_t>(bytes.data(), bytes.size(), "bound"); },
              ::testing::ThrowsMessage<WireError>(HasSubstr("malformed bound message")));
}

TEST(Wire, InvalidContentIsRefusedWithItsReason) {
  Job job;
  job.configuration = two_objects();
  job.active = 1;
  job_t m = to_wire(job, {}, "");
  m.active = 2;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("not in the configuration")));
  m = to_wire(job, {}, "");
  m.configuration.poses[0].position[1] = NAN;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("not finite")));
  m = to_wire(job, {}, "");
  m.configuration.objects = {4, 1};
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("ascending")));
  m = to_wire(job, {}, "");
  m.cost = 9;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("unknown cost")));
  m = to_wire(job, {}, "");
  m.samples = 5000;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("samples must be in")));
  m = to_wire(job, {}, "");
  m.position_noise = -1;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("pose noise")));
  m = to_wire(job, {}, "");
  m.statistic = job_t::STATISTIC_QUANTILE;
  m.quantile = 0;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("quantile must be in")));
  m = to_wire(job, {}, "");
  m.budget_offset = INFINITY;
  EXPECT_THAT([&] { from_wire(m); }, ::testing::ThrowsMessage<WireError>(HasSubstr("budget_offset")));
  outcome_t o = to_wire(Outcome{}, {}, "");
  o.status = 17;
  EXPECT_THAT([&] { from_wire(o); }, ::testing::ThrowsMessage<WireError>(HasSubstr("unknown status")));
}

}  // namespace
}  // namespace sda
