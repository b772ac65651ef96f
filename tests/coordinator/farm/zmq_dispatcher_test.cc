// Tests the farm's work plane (coordinator/farm/zmq_dispatcher.h, worker/farm/farm_worker.h) over ZeroMQ
// inproc:// in one process: the plan equals the embedded one, leases redo hung jobs, and
// malformed or foreign messages are counted and ignored.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <thread>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/farm/lcm_bus.h"
#include "common/farm/scene_bundle.h"
#include "common/farm/wire.h"
#include "common/farm/zmq_native.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "common/search/thread_pool_dispatcher.h"
#include "coordinator/farm/zmq_dispatcher.h"
#include "coordinator/search/planner.h"
#include "sda/bound_t.hpp"
#include "tests/doubles/settles_as_given.h"
#include "worker/engines/simulator_stack.h"
#include "worker/farm/farm_worker.h"
#include "worker/farm/worker_process.h"
#include "worker/simbody/simbody_simulator.h"
#include "worker/simulation/local_simulator.h"
#include "worker/synthetic/synthetic_simulator.h"

namespace sda {
namespace {

const std::string kScene = std::string(SDA_SOURCE_DIR) + "/scenes/benchmark/container6.yaml";

// Worker threads for the duration of a test.
class Workers {
 public:
  Workers(ZmqContext& context, const std::string& endpoint, int count, SimulatorFactory factory,
          const std::string& farm = "sda", std::shared_ptr<LiveBounds> bounds = nullptr) {
    for (int i = 0; i < count; ++i) {
      FarmWorkerSettings s;
      s.coordinator = endpoint;
      s.farm_id = farm;
      static std::atomic<int> serial{0};  // identities must be unique on a ROUTER
      s.worker_id = farm + "-worker-" + std::to_string(serial++);
      s.scene_dir = std::filesystem::temp_directory_path() / ("sda-farm-test-" + std::to_string(::getpid()));
      s.request_interval = 0.1;
      s.bounds = bounds;
      workers_.push_back(std::make_unique<FarmWorker>(context, s, factory));
    }
    for (auto& w : workers_) threads_.emplace_back([this, &w] { w->run(stop_); });
  }
  ~Workers() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }
  FarmWorker& operator[](int i) { return *workers_[i]; }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<FarmWorker>> workers_;
  std::vector<std::thread> threads_;
};

SimulatorFactory synthetic(std::uint64_t seed) {
  return [seed](const Scene&) { return std::make_unique<SyntheticSimulator>(seed); };
}

void expect_same_plan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.ranked.size(), b.ranked.size());
  for (std::size_t r = 0; r < a.ranked.size(); ++r) {
    EXPECT_EQ(a.ranked[r].order, b.ranked[r].order);
    EXPECT_EQ(a.ranked[r].cost, b.ranked[r].cost);
  }
  EXPECT_EQ(a.statistics.simulated, b.statistics.simulated);
}

Plan embedded(const Simulator& sim, const Scene& scene, const Configuration& root) {
  ThreadPoolDispatcher pool(sim, 2);
  return Planner(scene, pool, PlannerSettings{}).plan(root);
}

TEST(Farm, SyntheticPlanOverZeroMqEqualsTheEmbeddedPlan) {
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(77);
  const Configuration root = synthetic_configuration(6);
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-synthetic", bundle_scene(kScene, scene), {"sda", "plan-1"});
  Workers workers(context, dispatcher.endpoint(), 2, synthetic(77));
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  expect_same_plan(farm, embedded(sim, scene, root));
  EXPECT_EQ(dispatcher.counters().scenes_sent, 2);  // once per worker
  EXPECT_EQ(dispatcher.counters().malformed, 0);
}

TEST(Farm, WithFiniteDropsOutcomesWhoseObjectsFellOutAreAcceptedAndThePlanIsTheEmbeddedOne) {
  // Synthetic, failing often: with finite drops its out_of_workspace steps are ok with one or
  // two objects fallen out of the child. The farm must take those smaller children as the job's.
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(91, 0.35);
  const Configuration root = synthetic_configuration(6);
  PlannerSettings settings;
  settings.drops = DropPolicy::finite;
  settings.time_limit = 20;  // it takes a tenth of a second; refused outcomes would never end it
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-drops", bundle_scene(kScene, scene), {"sda", "plan-d"});
  Workers workers(context, dispatcher.endpoint(), 2,
                  [](const Scene&) { return std::make_unique<SyntheticSimulator>(91, 0.35); });
  Planner planner(scene, dispatcher, settings);
  std::atomic<int> with_falls{0};
  planner.on_outcome([&](const Configuration&, int, const Outcome& o) { with_falls += !o.dropped.empty(); });
  const Plan farm = planner.plan(root);
  EXPECT_EQ(farm.status, PlanStatus::optimal);
  ThreadPoolDispatcher pool(sim, 2);
  expect_same_plan(farm, Planner(scene, pool, settings).plan(root));
  EXPECT_GT(with_falls, 0);  // the instance tests what it says: such outcomes crossed
  EXPECT_EQ(dispatcher.counters().implausible, 0);
}

TEST(Farm, WithAFarmKeyOnlyWorkersHoldingItGetWork) {
  // CURVE over loopback TCP. Three workers cannot take part: one without a key, one with
  // another farm's, one with this farm's server key but a client key of its own (the ZAP
  // handler refuses it). They simulate with another seed, so their costs lie: had any of their
  // outcomes been taken, the plan would not be the honest embedded one.
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(77), liar(78);
  const Configuration root = synthetic_configuration(5);
  ASSERT_NE(embedded(liar, scene, root).ranked.front().cost, embedded(sim, scene, root).ranked.front().cost)
      << "the liars' plan must differ from the honest one for this test to tell them apart";
  const FarmKey key = generate_farm_key(), other = generate_farm_key();
  ZmqContext context;
  WorkPlaneSettings settings{"sda", "plan-k"};
  settings.key = key;
  ZmqDispatcher dispatcher(context, "tcp://127.0.0.1:*", bundle_scene(kScene, scene), settings);
  FarmKey impostor = key;
  impostor.client_public = other.client_public;
  impostor.client_secret = other.client_secret;
  std::vector<std::unique_ptr<FarmWorker>> workers;
  for (const std::optional<FarmKey>& k : {std::optional<FarmKey>{}, std::optional<FarmKey>{other},
                                          std::optional<FarmKey>{impostor}, std::optional<FarmKey>{key}}) {
    FarmWorkerSettings s;
    s.coordinator = dispatcher.endpoint();
    s.worker_id = "keyed-" + std::to_string(workers.size());
    s.scene_dir = std::filesystem::temp_directory_path() / ("sda-farm-key-test-" + std::to_string(::getpid()));
    s.request_interval = 0.1;
    s.key = k;
    workers.push_back(
        std::make_unique<FarmWorker>(context, s, synthetic(k && k->client_secret == key.client_secret ? 77 : 78)));
  }
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (auto& w : workers) threads.emplace_back([&w, &stop] { w->run(stop); });
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  stop = true;
  for (auto& t : threads) t.join();
  expect_same_plan(farm, embedded(sim, scene, root));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(workers[i]->counters().jobs, 0) << "worker " << i;
  EXPECT_GT(workers[3]->counters().jobs, 0);
  EXPECT_EQ(dispatcher.counters().malformed, 0);
  EXPECT_GE(dispatcher.counters().handshakes_refused, 1) << "the impostor's handshake was refused, and counted";
}

TEST(Farm, SimbodyPlanOverZeroMqEqualsTheEmbeddedPlan) {
  const std::string file = std::string(SDA_SOURCE_DIR) + "/scenes/examples/three_cartons.yaml";
  const Scene scene = load_scene(file);
  const SimbodySimulator simulator(scene);
  const Configuration root = simulator.settle(perceived_configuration(scene)).child;
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-simbody", bundle_scene(file, scene), {"sda", "plan-2"});
  Workers workers(context, dispatcher.endpoint(), 2,
                  [](const Scene& s) { return std::make_unique<SimbodySimulator>(s); });
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  ASSERT_FALSE(farm.ranked.empty());
  expect_same_plan(farm, embedded(simulator, scene, root));  // bit-identical costs across processes' threads
}

TEST(Farm, WorkersSimulateLocallyWhenTheJobsAskAndGiveTheEmbeddedLocalPlan) {
  // Two stacks 1 m apart: with locality each removal simulates its own stack only.
  // Workers that honour Job::local give, to the bit, the plan of sda plan --local; and not the
  // whole-scene plan, whose resting stack jitters by micrometres (docs/simulation.md).
  const std::string file = std::string(SDA_TEST_DATA_DIR) + "/two_stacks.yaml";
  const Scene scene = load_scene(file);
  const SimbodySimulator simulator(scene);
  const LocalSimulator local(scene, simulator, simulator.settings());
  const Configuration root = simulator.settle(perceived_configuration(scene)).child;
  PlannerSettings settings;
  settings.local = true;
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-local", bundle_scene(file, scene), {"sda", "plan-local"});
  Workers workers(context, dispatcher.endpoint(), 2, [](const Scene& s) {  // sda-worker's simulator
    return std::make_unique<SimulatorStack>(s, EngineChoice::simbody);
  });
  const Plan farm = Planner(scene, dispatcher, settings).plan(root);
  ASSERT_FALSE(farm.ranked.empty());
  expect_same_plan(farm, embedded(local, scene, root));
  // The first step leaves the other stack exactly where it was only when it was left out; a
  // whole-scene simulation moves every resting object by micrometres.
  auto unmoved = [&](const Plan& plan) {
    const Outcome& first = plan.ranked[0].steps[0].outcome;
    int n = 0;
    for (std::size_t i = 0; i < first.child.objects.size(); ++i)
      for (std::size_t j = 0; j < root.objects.size(); ++j)
        if (root.objects[j] == first.child.objects[i] && root.poses[j].position == first.child.poses[i].position) ++n;
    return n;
  };
  EXPECT_EQ(unmoved(farm), 2) << "the workers did not simulate locally";
  EXPECT_EQ(unmoved(embedded(simulator, scene, root)), 0);
}

// Never answers its first job: a worker that hangs.
class HangingOnce final : public Simulator {
 public:
  explicit HangingOnce(std::uint64_t seed) : inner_(seed) {}
  Outcome simulate(const Job& job) const override {
    if (!hung_.exchange(true)) std::this_thread::sleep_for(std::chrono::seconds(4));
    return inner_.simulate(job);
  }
  Outcome settle(const Configuration& c) const override { return inner_.settle(c); }

 private:
  SyntheticSimulator inner_;
  mutable std::atomic<bool> hung_{false};
};

TEST(Farm, AHungJobIsRedoneElsewhereAfterItsLease) {
  // The hanging worker's first job outlives its 0.5 s lease: it goes to the healthy worker,
  // whose answer counts; the hanging worker's late answer (after 4 s) is a duplicate. The plan
  // waits for that late answer before it ends, so the duplicate is seen, not just possible.
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(5);
  const Configuration root = synthetic_configuration(4);
  ZmqContext context;
  WorkPlaneSettings settings{"sda", "plan-3"};
  settings.job_deadline = 0.5;  // far shorter than the 4 s hang
  ZmqDispatcher dispatcher(context, "inproc://farm-hang", bundle_scene(kScene, scene), settings);
  Workers hanging(context, dispatcher.endpoint(), 1, [](const Scene&) { return std::make_unique<HangingOnce>(5); });
  Workers healthy(context, dispatcher.endpoint(), 1, synthetic(5));
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  expect_same_plan(farm, embedded(sim, scene, root));
  EXPECT_GE(dispatcher.counters().requeued, 1);
  for (int i = 0; i < 200 && dispatcher.counters().duplicates == 0; ++i) dispatcher.wait_any_for(0.05);  // ≤ 10 s
  // While it hung, the hanging worker was given more jobs, each redone elsewhere too: however
  // many, every outcome the plan used is the healthy worker's.
  EXPECT_GE(dispatcher.counters().duplicates, 1) << "the hung job's late outcome";
  EXPECT_EQ(healthy[0].outcomes_sent(), dispatcher.counters().outcomes) << "every used outcome is the healthy one's";
}

// Stops a job as exceeds_budget when its live budget is below its cost of 1.5, else finishes it.
class LiveBudgetProbe final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    o.costs.swept_volume = o.costs.weighted_swept_volume = 1.5;  // what passive objects cost at least: 1
    if (job.live_budget && job.live_budget() < 1.5) o.status = OutcomeStatus::exceeds_budget;
    return o;
  }
};

TEST(Farm, ARerunToTheEndIsDeafToLiveBounds) {
  // The farm has heard a limit of 2 for the plan; a job whose path so far plus bound is 1 then
  // has a live budget of 1, below its cost. An ordinary job stops on it; a rerun to the end
  // (live_bounds false, as the planner sends when a budget did not cut) must not.
  const Scene scene = load_scene(kScene);
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-live", bundle_scene(kScene, scene),
                           WorkPlaneSettings{"sda", "plan-l"});
  auto bounds = std::make_shared<LiveBounds>();
  bounds->update("plan-l", 2.0);
  Workers worker(
      context, dispatcher.endpoint(), 1, [](const Scene&) { return std::make_unique<LiveBudgetProbe>(); }, "sda",
      bounds);
  Job job;
  job.configuration = synthetic_configuration(3);
  job.active = job.configuration.objects[0];
  job.budget_offset = 1.0;
  job.id = 1;
  dispatcher.submit(job);
  job.id = 2;
  job.live_bounds = false;
  dispatcher.submit(job);
  std::map<std::int64_t, OutcomeStatus> status;
  for (int i = 0; i < 2; ++i) {
    const Outcome o = dispatcher.wait_any();
    status[o.job_id] = o.status;
  }
  EXPECT_EQ(status[1], OutcomeStatus::exceeds_budget);
  EXPECT_EQ(status[2], OutcomeStatus::ok);
}

TEST(Farm, GarbageAndOtherFarmsAreCountedAndIgnored) {
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(9);
  const Configuration root = synthetic_configuration(4);
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-garbage", bundle_scene(kScene, scene), {"sda", "plan-4"});
  // A peer that sends nonsense: a bad type, a bad payload, the wrong number of frames.
  zmq::socket_t rogue(native(context), zmq::socket_type::dealer);
  rogue.connect(dispatcher.endpoint());
  rogue.send(zmq::str_buffer("hello"), zmq::send_flags::sndmore);
  rogue.send(zmq::str_buffer("world"), zmq::send_flags::none);
  rogue.send(zmq::str_buffer("request"), zmq::send_flags::sndmore);
  rogue.send(zmq::str_buffer("\x01\x02\x03"), zmq::send_flags::none);
  rogue.send(zmq::str_buffer("lonely"), zmq::send_flags::none);
  Workers other_farm(context, dispatcher.endpoint(), 1, synthetic(9), "another-farm");
  Workers ours(context, dispatcher.endpoint(), 1, synthetic(9));
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  expect_same_plan(farm, embedded(sim, scene, root));
  EXPECT_GE(dispatcher.counters().malformed, 3);
  EXPECT_GE(dispatcher.counters().foreign, 1);
  EXPECT_EQ(other_farm[0].counters().jobs, 0);
}

TEST(Farm, JobsAWorkerLosesAreRedoneWhenItsRequestsDoNotListThem) {
  // A peer that registers as a one-thread worker and swallows every job it is sent, while its
  // requests keep saying it holds none: those jobs were lost, and must be redone elsewhere.
  const Scene scene = load_scene(kScene);
  const SyntheticSimulator sim(11);
  const Configuration root = synthetic_configuration(4);
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-lossy", bundle_scene(kScene, scene), {"sda", "plan-5"});
  std::atomic<bool> stop{false};
  std::atomic<int> swallowed{0};
  std::thread lossy([&] {
    zmq::socket_t s(native(context), zmq::socket_type::dealer);
    s.set(zmq::sockopt::routing_id, "lossy");
    s.connect(dispatcher.endpoint());
    while (!stop) {
      work_request_t m;
      m.farm_id = "sda";
      m.worker_id = "lossy";
      m.engine = "simbody";
      m.threads = 1;
      m.free_slots = 1;
      m.num_jobs = 0;
      const auto bytes = encode(m);
      const std::array<zmq::const_buffer, 2> frames{zmq::str_buffer("request"), zmq::buffer(bytes)};
      zmq::send_multipart(s, frames);
      std::vector<zmq::message_t> parts;
      zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, std::chrono::milliseconds(200)) > 0)
        while (zmq::recv_multipart(s, std::back_inserter(parts), zmq::recv_flags::dontwait)) {
          if (parts[0].to_string() == "job") ++swallowed;
          parts.clear();
        }
    }
  });
  Workers healthy(context, dispatcher.endpoint(), 1, synthetic(11));
  const Plan farm = Planner(scene, dispatcher, PlannerSettings{}).plan(root);
  stop = true;
  lossy.join();
  expect_same_plan(farm, embedded(sim, scene, root));
  EXPECT_GT(swallowed, 0);
  EXPECT_GE(dispatcher.counters().requeued, swallowed);
}

// A hand-driven worker on a DEALER socket: what a peer can send, frame by frame.
class RawPeer {
 public:
  // With `client_public`, a CURVE client of the server key `server_public`.
  RawPeer(ZmqContext& context, const std::string& endpoint, const std::string& id = "raw-peer",
          std::string engine = "simbody", const std::string& client_public = "", const std::string& client_secret = "",
          const std::string& server_public = "")
      : socket_(native(context), zmq::socket_type::dealer), engine_(std::move(engine)) {
    socket_.set(zmq::sockopt::routing_id, id);
    socket_.set(zmq::sockopt::linger, 0);
    if (!client_public.empty()) {
      socket_.set(zmq::sockopt::curve_serverkey, server_public);
      socket_.set(zmq::sockopt::curve_publickey, client_public);
      socket_.set(zmq::sockopt::curve_secretkey, client_secret);
    }
    socket_.connect(endpoint);
  }
  // Asks for one job, saying it holds the scene already.
  void request(const std::string& scene_hash) {
    work_request_t m;
    m.farm_id = "sda";
    m.worker_id = "raw-peer";
    m.engine = engine_;
    m.threads = 1;
    m.free_slots = 1;
    m.num_jobs = 0;
    m.scene_hash = scene_hash;
    send("request", encode(m));
  }
  // The next job sent to it, within 10 s; asks again every 100 ms meanwhile.
  Job next_job(const std::string& scene_hash) {
    if (auto job = job_within(scene_hash, std::chrono::seconds(10))) return *job;
    throw std::runtime_error("no job reached the peer within 10 s");
  }
  std::optional<Job> job_within(const std::string& scene_hash, std::chrono::milliseconds wait) {
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < deadline) {
      request(scene_hash);
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, std::chrono::milliseconds(100)) <= 0) continue;
      std::vector<zmq::message_t> parts;
      while (zmq::recv_multipart(socket_, std::back_inserter(parts), zmq::recv_flags::dontwait)) {
        if (parts.size() == 2 && parts[0].to_string() == "job")
          return from_wire(decode<job_t>(parts[1].data(), parts[1].size(), "job"));
        parts.clear();
      }
    }
    return std::nullopt;
  }
  // An outcome for `job_id` of `plan`, costing `cost`.
  void outcome(std::int64_t job_id, const Configuration& child, double cost, const std::string& plan) {
    Outcome o;
    o.job_id = job_id;
    o.child = child;
    o.costs = {0, 0, cost, cost};
    send("outcome", encode(to_wire(o, {"sda", plan, 0, now_utime()}, "raw-peer")));
  }

  // Any two frames.
  void send(const char* type, const std::vector<std::uint8_t>& bytes) {
    const std::array<zmq::const_buffer, 2> frames{zmq::buffer(std::string_view(type)), zmq::buffer(bytes)};
    zmq::send_multipart(socket_, frames);
  }

 private:
  zmq::socket_t socket_;
  std::string engine_;
};

// Waits at most 20 s for an outcome, and sets `go` once `ready` holds of the counters (and at
// the end, whatever they say): a peer thread that must not send its next frame before the
// dispatcher has counted the ones before it, since two sockets keep no order between them.
std::optional<Outcome> outcome_releasing(ZmqDispatcher& dispatcher, std::atomic<bool>& go,
                                         const std::function<bool(const WorkPlaneCounters&)>& ready) {
  std::optional<Outcome> o;
  for (int i = 0; i < 400 && !o; ++i) {
    o = dispatcher.wait_any_for(0.05);
    if (ready(dispatcher.counters())) go = true;
  }
  go = true;
  return o;
}

// Job 1: removing the first of three synthetic objects, the job the raw-peer tests answer.
Job first_of_three() {
  Job job;
  job.configuration = synthetic_configuration(3);
  job.active = job.configuration.objects[0];
  job.id = 1;
  return job;
}

TEST(Farm, AWorkerOfAnotherEngineIsGivenNoJobs) {
  // One plan, one engine: a Simbody plan's job waits while a MuJoCo worker asks for work, and
  // goes to the Simbody worker that asks after it.
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-engines", bundle, {"sda", "plan-e"});
  Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  bool mujoco_got_one = true;
  EngineKind engine_asked = EngineKind::mujoco;
  std::thread peers([&] {
    RawPeer mujoco(context, dispatcher.endpoint(), "mujoco-peer", "mujoco");
    mujoco_got_one = mujoco.job_within(bundle.hash, std::chrono::milliseconds(500)).has_value();
    RawPeer simbody(context, dispatcher.endpoint(), "simbody-peer");
    const Job got = simbody.next_job(bundle.hash);
    engine_asked = got.engine;
    simbody.outcome(got.id, child, 1.0, "plan-e");
  });
  dispatcher.submit(job);
  const Outcome out = dispatcher.wait_any();
  peers.join();
  EXPECT_FALSE(mujoco_got_one) << "a MuJoCo worker got a Simbody plan's job";
  EXPECT_EQ(out.job_id, 1);
  EXPECT_EQ(engine_asked, EngineKind::simbody);
  EXPECT_GT(dispatcher.counters().other_engine, 0);
  EXPECT_EQ(dispatcher.counters().jobs_sent, 1);
}

TEST(Farm, DuplicateStaleAndOtherPlansOutcomesAreCountedAndTheFirstWins) {
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-duplicates", bundle, {"sda", "plan-d"});
  Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  std::thread peer_thread([&] {
    RawPeer peer(context, dispatcher.endpoint());
    const Job first = peer.next_job(bundle.hash);
    peer.outcome(first.id, child, 9.0, "another-plan");  // foreign: not this plan's
    peer.outcome(998, child, 9.0, "plan-d");             // stale: job 998 was never out
    peer.outcome(999, child, 9.0, "plan-d");             // and 999
    peer.outcome(first.id, child, 1.25, "plan-d");       // the outcome
    const Job second = peer.next_job(bundle.hash);
    peer.outcome(first.id, child, 7.0, "plan-d");  // duplicate: job 1 is done
    peer.outcome(second.id, child, 1.5, "plan-d");
  });
  dispatcher.submit(job);
  const Outcome first = dispatcher.wait_any();
  job.id = 2;
  dispatcher.submit(job);
  const Outcome second = dispatcher.wait_any();
  peer_thread.join();
  EXPECT_EQ(first.job_id, 1);
  EXPECT_EQ(first.costs.weighted_swept_volume, 1.25);  // neither the foreign 9 nor the later 7
  EXPECT_EQ(second.job_id, 2);
  EXPECT_EQ(second.costs.weighted_swept_volume, 1.5);
  const WorkPlaneCounters c = dispatcher.counters();
  EXPECT_EQ(c.outcomes, 2);
  EXPECT_EQ(c.foreign, 1);
  EXPECT_EQ(c.stale, 2);  // two, against one duplicate: a swap of the two counters shows
  EXPECT_EQ(c.duplicates, 1);
  EXPECT_EQ(c.malformed, 0);
}

TEST(Farm, AnEarlierPartsLateOutcomeIsStaleAndNeverTakenForTheNextPartsJob) {
  // A plan made of parts (independent piles): each part's planner numbers its jobs from 1 again.
  // Job 1 of the first part is still out when the second part's job 1 goes to the same peer; the
  // first one's late outcome must not answer the second.
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-parts", bundle, {"sda", "plan-p"});
  const Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  std::thread peer_thread([&] {
    RawPeer peer(context, dispatcher.endpoint());
    const Job first = peer.next_job(bundle.hash);
    const Job second = peer.next_job(bundle.hash);
    peer.outcome(first.id, child, 9.0, "plan-p");           // late: the first part's
    peer.outcome(second.id, child, 1.25, "plan-p/pile-2");  // the answer
  });
  dispatcher.submit(job);
  for (int i = 0; i < 400 && dispatcher.counters().jobs_sent < 1; ++i) dispatcher.wait_any_for(0.05);
  ASSERT_EQ(dispatcher.counters().jobs_sent, 1);
  dispatcher.begin_plan("plan-p/pile-2");
  EXPECT_EQ(dispatcher.plan_id(), "plan-p/pile-2");
  dispatcher.submit(job);  // job 1 again, of the second part
  const Outcome out = dispatcher.wait_any();
  peer_thread.join();
  EXPECT_EQ(out.job_id, 1);
  EXPECT_EQ(out.costs.weighted_swept_volume, 1.25);
  const WorkPlaneCounters c = dispatcher.counters();
  EXPECT_EQ(c.stale, 1);
  EXPECT_EQ(c.foreign, 0);  // an earlier part of this plan is not another plan
  EXPECT_EQ(c.abandoned, 1);
}

TEST(Farm, OutcomesFromAPeerNotLeasedTheJobOrThatCannotBeItsAreRefused) {
  // A stranger learns a job id (heartbeats and the cache channel carry the plan) and answers it
  // first; the worker leased the job answers with a child that is not the job's, then with a
  // cost below what passive objects can cost; then truthfully. Only the last one counts.
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-spoofed", bundle, {"sda", "plan-s"});
  const Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  std::atomic<bool> refused_three{false};
  std::thread peers([&] {
    RawPeer leased(context, dispatcher.endpoint(), "leased");
    const Job got = leased.next_job(bundle.hash);
    RawPeer stranger(context, dispatcher.endpoint(), "stranger");
    stranger.outcome(got.id, child, 1.1, "plan-s");
    leased.outcome(got.id, job.configuration, 1.2, "plan-s");  // the active object still in it
    leased.outcome(got.id, child, 0.5, "plan-s");              // c_w below 1 with passive objects
    // Two sockets keep no order between them: the truthful answer waits until the dispatcher
    // has counted the other three, or the stranger's would count as a duplicate instead.
    while (!refused_three) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    leased.outcome(got.id, child, 1.25, "plan-s");
  });
  dispatcher.submit(job);
  const std::optional<Outcome> arrived = outcome_releasing(
      dispatcher, refused_three, [](const WorkPlaneCounters& seen) { return seen.not_leased + seen.implausible >= 3; });
  peers.join();
  ASSERT_TRUE(arrived.has_value());
  const Outcome o = *arrived;
  EXPECT_EQ(o.costs.weighted_swept_volume, 1.25);
  const WorkPlaneCounters c = dispatcher.counters();
  EXPECT_EQ(c.not_leased, 1);
  EXPECT_EQ(c.implausible, 2);
  EXPECT_EQ(c.outcomes, 1);
}

// Reports the live budget it sees: waits (up to 10 s) for the farm's bound to reach it, and
// returns that budget as the step's cost.
class LiveBudgetReporter final : public SettlesAsGiven {
 public:
  Outcome simulate(const Job& job) const override {
    Outcome o = removed(job);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (job.live_budget && !std::isfinite(job.live_budget()) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    o.costs.weighted_swept_volume = job.live_budget ? job.live_budget() : -1;
    o.costs.swept_volume = 1;  // plausible: passive objects cost at least 1
    return o;
  }
};

TEST(Farm, ABoundOnTheControlPlaneReachesRunningJobsAsTheirLiveBudget) {
  // The whole path: an SDA_BOUND message on LCM, the worker process's subscription, LiveBounds,
  // the job's live budget inside the simulator. Limit 5 − the job's offset 2 = a budget of 3.
  const Scene scene = load_scene(kScene);
  LcmBus bus("memq://");
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "inproc://farm-bound-path", bundle_scene(kScene, scene), {"sda", "plan-bp"});
  WorkerProcessSettings ws;
  ws.coordinator = dispatcher.endpoint();
  ws.worker.threads = 1;
  ws.worker.request_interval = 0.05;
  WorkerProcess worker(context, bus, ws, [](const Scene&) { return std::make_unique<LiveBudgetReporter>(); });
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.run(stop); });
  std::thread bound_thread([&] {  // until heard: the subscription starts inside run()
    for (int i = 0; i < 500 && !stop; ++i) {
      bound_t m;
      m.utime = now_utime();
      m.farm_id = "sda";
      m.plan_id = i % 2 ? "plan-bp" : "another-plan";  // the other plan's bound must not apply
      m.limit = i % 2 ? 5.0 : 0.5;
      m.best = m.limit;
      bus.publish(kBoundChannel, m);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  Job job;
  job.id = 1;
  job.configuration = synthetic_configuration(3);
  job.active = job.configuration.objects[0];
  job.budget_offset = 2.0;
  dispatcher.submit(job);
  const Outcome o = dispatcher.wait_any();
  stop = true;
  bound_thread.join();
  worker_thread.join();
  EXPECT_EQ(o.costs.weighted_swept_volume, 3.0);
}

TEST(Farm, AFrameOverTheSizeLimitClosesItsConnectionIsCountedAndTheFarmGoesOn) {
  // Over TCP: inproc:// has no decoder, so no size limit. A 17 MB frame passes the 16 MB limit;
  // ZeroMQ drops it with its connection, and the coordinator counts the closed connection.
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  ZmqContext context;
  ZmqDispatcher dispatcher(context, "tcp://127.0.0.1:*", bundle, {"sda", "plan-big"});
  const Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  RawPeer big(context, dispatcher.endpoint(), "big");
  big.send("outcome", std::vector<std::uint8_t>(17u << 20, 0x5a));
  std::atomic<bool> counted{false};
  std::thread honest_thread([&] {
    RawPeer honest(context, dispatcher.endpoint(), "honest");
    const Job got = honest.next_job(bundle.hash);
    honest.outcome(got.id, child, 1.25, "plan-big");
    while (!counted) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // its own close is not the one
  });
  dispatcher.submit(job);
  std::optional<Outcome> o;
  for (int i = 0; i < 200 && (!o || dispatcher.counters().connections_closed == 0); ++i)  // at most 10 s
    if (auto got = dispatcher.wait_any_for(0.05)) o = got;
  const std::int64_t closed = dispatcher.counters().connections_closed;
  counted = true;
  honest_thread.join();
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->costs.weighted_swept_volume, 1.25);
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(dispatcher.counters().outcomes, 1);
}

TEST(Farm, WithAFarmKeyARawPeersOutcomeForALeasedJobIsRefusedAndCounted) {
  // A peer that learnt a job id from the control plane answers it first over CURVE with its own
  // client key: the ZAP handler refuses its handshake (counted), so its outcome never arrives,
  // and the job's answer is the leased worker's.
  const SceneBundle bundle = bundle_scene(kScene, load_scene(kScene));
  const FarmKey key = generate_farm_key(), other = generate_farm_key();
  ZmqContext context;
  WorkPlaneSettings settings{"sda", "plan-kr"};
  settings.key = key;
  ZmqDispatcher dispatcher(context, "tcp://127.0.0.1:*", bundle, settings);
  const Job job = first_of_three();
  const Configuration child = without(job.configuration, job.active);
  std::atomic<bool> stranger_refused{false};
  std::thread peers([&] {
    RawPeer leased(context, dispatcher.endpoint(), "leased", "simbody", key.client_public, key.client_secret,
                   key.server_public);
    const Job got = leased.next_job(bundle.hash);
    RawPeer stranger(context, dispatcher.endpoint(), "stranger", "simbody", other.client_public, other.client_secret,
                     key.server_public);
    stranger.outcome(got.id, child, 9.0, "plan-kr");
    while (!stranger_refused) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    leased.outcome(got.id, child, 1.25, "plan-kr");
  });
  dispatcher.submit(job);
  const std::optional<Outcome> o = outcome_releasing(
      dispatcher, stranger_refused, [](const WorkPlaneCounters& seen) { return seen.handshakes_refused > 0; });
  peers.join();
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->costs.weighted_swept_volume, 1.25);
  EXPECT_GE(dispatcher.counters().handshakes_refused, 1);
  EXPECT_EQ(dispatcher.counters().outcomes, 1);
  EXPECT_EQ(dispatcher.counters().not_leased, 0);  // it never got as far as the work plane
}

}  // namespace
}  // namespace sda
