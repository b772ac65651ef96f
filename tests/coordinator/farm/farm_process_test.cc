// Tests coordinator/farm/farm_coordinator.h and worker/farm/worker_process.h together over LCM memq://
// and ZeroMQ inproc://: the worker finds the coordinator from its heartbeat, the plan equals
// the embedded one, and the control plane carries a cache entry for every simulated node and
// the final plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <thread>

#include "common/scene/scene_loader.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/farm/farm_coordinator.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "worker/farm/worker_process.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

TEST(FarmProcesses, WorkerDiscoversTheCoordinatorAndTheControlPlaneTellsAll) {
  const std::string file = std::string(SDA_SOURCE_DIR) + "/scenes/benchmark/container6.yaml";
  const Scene scene = load_scene(file);
  const Configuration root = synthetic_configuration(5);
  LcmBus bus("memq://");
  ZmqContext context;

  std::mutex mutex;
  std::condition_variable arrived;
  int cache_entries = 0;
  std::vector<std::pair<double, double>> bounds;  // limit, best, as published (< 0: none yet)
  std::vector<std::string> summary_order;
  bus.subscribe<cache_entry_t>(kCacheChannel, [&](const cache_entry_t&) {
    std::lock_guard<std::mutex> lock(mutex);
    ++cache_entries;
  });
  bus.subscribe<bound_t>(kBoundChannel, [&](const bound_t& m) {
    std::lock_guard<std::mutex> lock(mutex);
    bounds.push_back({m.limit, m.best});
  });
  bus.subscribe<plan_summary_t>(kPlanChannel, [&](const plan_summary_t& m) {
    std::lock_guard<std::mutex> lock(mutex);
    summary_order = m.object_names;
    arrived.notify_all();
  });

  FarmCoordinatorSettings settings;
  settings.bind = "inproc://farm-processes";
  settings.work = {"sda", "plan-p"};
  FarmCoordinator coordinator(context, bus, scene, bundle_scene(file, scene), PlannerSettings{}, settings);

  WorkerProcessSettings ws;  // no coordinator given: discover it
  ws.worker.threads = 2;
  ws.worker.request_interval = 0.1;
  WorkerProcess worker(context, bus, ws, [](const Scene&) { return std::make_unique<SyntheticSimulator>(3); });
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.run(stop); });

  const Plan plan = coordinator.plan(root);
  {
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(arrived.wait_for(lock, std::chrono::seconds(10), [&] { return !summary_order.empty(); }));
  }
  ASSERT_EQ(plan.ranked.size(), 2u);  // top-K of 2: the bound a branch must beat is the second's cost
  stop = true;
  worker_thread.join();

  const SyntheticSimulator sim(3);
  ThreadPoolDispatcher pool(sim, 1);
  const Plan embedded = Planner(scene, pool, PlannerSettings{}).plan(root);
  ASSERT_FALSE(plan.ranked.empty());
  EXPECT_EQ(plan.ranked[0].order, embedded.ranked[0].order);
  EXPECT_EQ(plan.ranked[0].cost, embedded.ranked[0].cost);
  EXPECT_EQ(worker.coordinators(), std::vector<std::string>{"inproc://farm-processes"});
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(cache_entries, plan.statistics.simulated);
  // Every bound is the K-th best cost when it was published: none (−1) until two sequences are
  // known, then falling, and the last is the plan's second cost; `best` is the first's. A
  // coordinator publishing the best cost as the limit would end on ranked[0]'s.
  ASSERT_GE(bounds.size(), 2u);
  EXPECT_LT(bounds.front().first, 0) << "the first sequence alone gives no K-th cost";
  EXPECT_EQ(bounds.back().first, plan.ranked[1].cost);
  EXPECT_EQ(bounds.back().second, plan.ranked[0].cost);
  ASSERT_NE(plan.ranked[0].cost, plan.ranked[1].cost);
  for (std::size_t i = 1; i < bounds.size(); ++i) {
    if (bounds[i - 1].first >= 0) {
      EXPECT_GE(bounds[i].first, 0) << "bound " << i;
      EXPECT_LE(bounds[i].first, bounds[i - 1].first) << "bound " << i;
    }
    if (bounds[i].first >= 0) {
      EXPECT_LE(bounds[i].second, bounds[i].first);
    }
    EXPECT_LE(bounds[i].second, bounds[i - 1].second);
  }
  ASSERT_EQ(summary_order.size(), plan.ranked[0].order.size());
  for (std::size_t i = 0; i < summary_order.size(); ++i)
    EXPECT_EQ(summary_order[i], scene.objects[plan.ranked[0].order[i]].name);
  EXPECT_EQ(bus.malformed(), 0);
}

TEST(FarmProcesses, HeartbeatsTellHowBusyEachProcessIs) {
  // Simulations of 50 ms on 2 worker threads, heartbeats every 20 ms: some heartbeats fall while
  // jobs run, so the worker reports 1–2 held jobs, never more than its threads, and the
  // coordinator reports jobs in flight. Neither reports any once the plan is done.
  const std::string file = std::string(SDA_SOURCE_DIR) + "/scenes/benchmark/container6.yaml";
  const Scene scene = load_scene(file);
  LcmBus bus("memq://");
  ZmqContext context;
  std::mutex mutex;
  std::condition_variable beat;
  int worker_max = 0, coordinator_max = 0;
  bool plan_done = false, idle_after_plan = false;
  bus.subscribe<heartbeat_t>(kHeartbeatChannel, [&](const heartbeat_t& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m.role == heartbeat_t::ROLE_WORKER) {
      worker_max = std::max(worker_max, m.busy);
      if (plan_done && m.busy == 0) idle_after_plan = true;
      beat.notify_all();
    } else {
      coordinator_max = std::max(coordinator_max, m.busy);
    }
  });

  FarmCoordinatorSettings settings;
  settings.bind = "inproc://farm-busy";
  settings.work = {"sda", "plan-b"};
  settings.heartbeat_interval = 0.02;
  FarmCoordinator coordinator(context, bus, scene, bundle_scene(file, scene), PlannerSettings{}, settings);
  WorkerProcessSettings ws;
  ws.coordinator = "inproc://farm-busy";
  ws.heartbeat_interval = 0.02;
  ws.worker.threads = 2;
  ws.worker.request_interval = 0.1;
  WorkerProcess worker(context, bus, ws,
                       [](const Scene&) { return std::make_unique<SyntheticSimulator>(3, 0.1, 0.05); });
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.run(stop); });
  coordinator.plan(synthetic_configuration(3));
  {
    std::unique_lock<std::mutex> lock(mutex);
    plan_done = true;
    // The worker beats every 20 ms; under load on 2 cores give it up to 10 s to say it is idle.
    EXPECT_TRUE(beat.wait_for(lock, std::chrono::seconds(10), [&] { return idle_after_plan; }))
        << "no worker heartbeat said 0 jobs within 10 s of the plan's end";
  }
  stop = true;
  worker_thread.join();

  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GE(worker_max, 1);
  EXPECT_LE(worker_max, 2);
  EXPECT_GE(coordinator_max, 1);
}

TEST(FarmProcesses, AdvertisedEndpointNamesThisHost) {
  EXPECT_EQ(advertised("inproc://x"), "inproc://x");
  EXPECT_EQ(advertised("tcp://10.1.2.3:5555"), "tcp://10.1.2.3:5555");
  const std::string a = advertised("tcp://*:5555");
  EXPECT_EQ(a.rfind("tcp://", 0), 0u);
  EXPECT_EQ(a.substr(a.size() - 5), ":5555");
  EXPECT_EQ(a.find('*'), std::string::npos);
}

}  // namespace
}  // namespace sda
