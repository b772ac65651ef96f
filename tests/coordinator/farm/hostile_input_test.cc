// Issue 14's wire findings, each reproduced against the real farm classes over LCM memq:// and
// ZeroMQ inproc://: the message that used to end a process is counted, and the process goes on
// and plans what it would have planned without it.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/farm/farm_key.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/scene_bundle.h"
#include "common/farm/wire.h"
#include "common/farm/zmq_native.h"
#include "common/scene/scene_loader.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/farm/farm_coordinator.h"
#include "coordinator/farm/zmq_dispatcher.h"
#include "coordinator/search/planner.h"
#include "sda/bound_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "tests/doubles/settles_as_given.h"
#include "worker/farm/worker_process.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

using namespace std::chrono_literals;

const std::string kScene = std::string(SDA_SOURCE_DIR) + "/scenes/benchmark/container6.yaml";

void put_int32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

// The first field after the 8-byte fingerprint and the 8-byte utime is farm_id's length.
constexpr std::size_t kFarmIdLength = 16;

heartbeat_t coordinator_heartbeat(const std::string& endpoint) {
  heartbeat_t m{};
  m.utime = now_utime();
  m.farm_id = "sda";
  m.sender_id = "stranger:1:coordinator";
  m.role = heartbeat_t::ROLE_COORDINATOR;
  m.work_endpoint = endpoint;
  return m;
}

// The plan one process makes with the synthetic simulator of `seed`: what the farm must match.
Plan planned_alone(const Scene& scene, std::uint64_t seed, const Configuration& root) {
  const SyntheticSimulator sim(seed);
  ThreadPoolDispatcher pool(sim, 1);
  return Planner(scene, pool, PlannerSettings{}).plan(root);
}

template <class Condition>
bool eventually(Condition condition) {
  for (int i = 0; i < 200; ++i) {
    if (condition()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return condition();
}

TEST(HostileInput, AWorkerSurvivesBadPacketsAndAnEndpointZeroMqRefusesThenWorksForARealCoordinator) {
  const Scene scene = load_scene(kScene);
  LcmBus bus("memq://");
  ZmqContext context;
  WorkerProcessSettings ws;  // discovering: the heartbeats decide where it works
  ws.worker.threads = 1;
  ws.worker.request_interval = 0.1;
  WorkerProcess worker(context, bus, ws, [](const Scene&) { return std::make_unique<SyntheticSimulator>(3); });
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.run(stop); });

  // Each of these ended every worker on the group: a heartbeat whose string length is 0
  // (std::length_error), a bound whose length is INT32_MIN (a 2 GiB over-read), and a
  // coordinator heartbeat naming the endpoint "x" (zmq connect threw EINVAL).
  auto zero = encode(coordinator_heartbeat("tcp://127.0.0.1:1"));
  put_int32(zero, kFarmIdLength, 0);
  bound_t bound{};
  bound.farm_id = "sda";
  auto negative = encode(bound);
  put_int32(negative, kFarmIdLength, 0x80000000u);
  ASSERT_TRUE(eventually([&] {
    bus.publish_bytes(kHeartbeatChannel, zero);
    bus.publish_bytes(kBoundChannel, negative);
    bus.publish(kHeartbeatChannel, coordinator_heartbeat("x"));
    const auto r = worker.refused();
    return r.lcm_malformed >= 2 && r.bad_endpoints == 1;
  }));

  // It is still there: it finds a real coordinator and works its plan to the end.
  FarmCoordinatorSettings settings;
  settings.bind = "inproc://hostile-worker";
  settings.work = {"sda", "plan-h"};
  FarmCoordinator coordinator(context, bus, scene, bundle_scene(kScene, scene), PlannerSettings{}, settings);
  const Configuration root = synthetic_configuration(4);
  const Plan plan = coordinator.plan(root);
  stop = true;
  worker_thread.join();

  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(plan.ranked.front().order, planned_alone(scene, 3, root).ranked.front().order);
  EXPECT_EQ(worker.refused().bad_endpoints, 1);  // "x" is never tried again
  EXPECT_EQ(worker.refused().work_loop_failures, 0);
  // The scene bundle it unpacked went with it.
  EXPECT_FALSE(
      std::filesystem::exists(std::filesystem::temp_directory_path() / ("sda-worker-" + std::to_string(::getpid()))));
}

// The synthetic simulator, stopping as the Simbody one does when the farm's live bound says the
// step can no longer matter: what a fake bound exploits.
class SyntheticHeedingLiveBounds final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = inner_.simulate(job);
    if (o.status == OutcomeStatus::ok && job.live_budget && o.costs.value(job.cost) > job.live_budget())
      o.status = OutcomeStatus::exceeds_budget;
    return o;
  }

 private:
  SyntheticSimulator inner_{3};
};

TEST(HostileInput, AKeyedFarmIgnoresAStrangersBoundsAndPlansExactly) {
  // Without a key, an SDA_BOUND of 0, spammed, had every job stop at its budget and run again.
  // With one, the stranger's bounds lack the farm key's tag: counted and dropped, and the
  // keyed farm does exactly the work of a plan made alone.
  const Scene scene = load_scene(kScene);
  const FarmKey key = generate_farm_key();
  LcmBus bus("memq://");
  bus.authenticate_with(key);
  ZmqContext context;
  WorkerProcessSettings ws;
  ws.worker.threads = 1;
  ws.worker.request_interval = 0.1;
  ws.worker.key = key;
  WorkerProcess worker(context, bus, ws, [](const Scene&) { return std::make_unique<SyntheticHeedingLiveBounds>(); });
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.run(stop); });
  std::thread stranger([&] {
    bound_t zero{};
    zero.farm_id = "sda";
    zero.plan_id = "plan-keyed";
    zero.limit = zero.best = 0;
    for (int i = 0; i < 2000 && !stop; ++i) {
      zero.utime = now_utime();
      bus.publish_bytes(kBoundChannel, encode(zero));
      std::this_thread::sleep_for(1ms);
    }
  });
  FarmCoordinatorSettings settings;
  settings.bind = "tcp://127.0.0.1:*";  // a port of the system's choosing: ctest runs two tests at once
  settings.work = {"sda", "plan-keyed"};
  settings.work.key = key;
  PlannerSettings planner;
  planner.time_limit = 60;  // a farm that cannot do the work stops instead of hanging the suite
  FarmCoordinator coordinator(context, bus, scene, bundle_scene(kScene, scene), planner, settings);
  const Configuration root = synthetic_configuration(4);
  const Plan plan = coordinator.plan(root);
  stop = true;
  stranger.join();
  worker_thread.join();

  const Plan alone = planned_alone(scene, 3, root);
  EXPECT_EQ(plan.status, PlanStatus::optimal);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(plan.ranked.front().order, alone.ranked.front().order);
  EXPECT_EQ(plan.statistics.simulated, alone.statistics.simulated);
  EXPECT_EQ(plan.statistics.simulations_run, alone.statistics.simulations_run);  // none rerun
  EXPECT_GT(worker.refused().unauthenticated, 0);
}

// A peer on the coordinator's work plane that sends whatever bytes it is given.
class RawDealer {
 public:
  RawDealer(ZmqContext& context, const std::string& endpoint) : socket_(native(context), zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::routing_id, "raw-dealer");
    socket_.connect(endpoint);
  }
  void send(const char* type, const std::vector<std::uint8_t>& bytes) {
    const std::array<zmq::const_buffer, 2> frames{zmq::buffer(std::string_view(type)), zmq::buffer(bytes)};
    zmq::send_multipart(socket_, frames);
  }

 private:
  zmq::socket_t socket_;
};

TEST(HostileInput, TheCoordinatorCountsFramesThatUsedToAbortItAndPlansOn) {
  const Scene scene = load_scene(kScene);
  const Configuration root = synthetic_configuration(4);
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://hostile-coordinator", bundle_scene(kScene, scene), {"sda", "plan-c"});
  RawDealer rogue(context, dispatcher.endpoint());
  // An outcome whose farm_id has length 0; a work request with num_jobs −1 (length_error, then
  // std::terminate); an outcome whose child claims 0x20000000 objects in 154 bytes (2 GB
  // allocated, then 4 × count wrapped and passed the generated check).
  auto zero = encode(to_wire(Outcome{}, {"sda", "plan-c", 0, 0}, "raw-dealer"));
  put_int32(zero, kFarmIdLength, 0);
  rogue.send("outcome", zero);
  work_request_t request{};
  request.farm_id = "sda";
  auto minus_one = encode(request);
  put_int32(minus_one, minus_one.size() - 4, 0xffffffffu);
  rogue.send("request", minus_one);
  auto huge = encode(to_wire(Outcome{}, {"", "", 0, 0}, ""));
  put_int32(huge, 8 + 8 + 5 + 5 + 8 + 8 + 5 + 1 + 32, 0x20000000u);
  rogue.send("outcome", huge);

  FarmWorkerSettings s;
  s.coordinator = dispatcher.endpoint();
  s.worker_id = "honest";
  s.request_interval = 0.1;
  s.scene_dir = std::filesystem::temp_directory_path() / ("sda-hostile-test-" + std::to_string(::getpid()));
  FarmWorker honest(context, s, [](const Scene&) { return std::make_unique<SyntheticSimulator>(5); });
  std::atomic<bool> stop{false};
  std::thread thread([&] { honest.run(stop); });
  const Plan plan = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  stop = true;
  thread.join();

  const Plan alone = planned_alone(scene, 5, root);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(plan.ranked.front().order, alone.ranked.front().order);
  EXPECT_EQ(plan.ranked.front().cost, alone.ranked.front().cost);
  EXPECT_EQ(dispatcher.counters().malformed, 3);
}

TEST(HostileInput, AJobWithWeightsOf1e300IsRefusedByTheWorkerThatReceivesIt) {
  // Finite, so it passed the old check; the cost tracker then threw on a simulation thread
  // and the worker aborted. The wire now bounds each weight (docs/scene-format.md, "Limits").
  Job job;
  job.configuration = synthetic_configuration(3);
  job.active = job.configuration.objects[0];
  job.weights = {1, 1, 1e300, 1, 1, 1};
  const auto bytes = encode(to_wire(job, {"sda", "p", 0, 0}, "hash"));
  EXPECT_THROW(from_wire(decode<job_t>(bytes.data(), bytes.size(), "job")), WireError);
}

}  // namespace
}  // namespace sda
