#include "worker/farm/farm_worker.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>

#include "common/farm/wire.h"
#include "common/farm/zmq_native.h"
#include "common/search/thread_pool_dispatcher.h"

namespace sda {

using Clock = std::chrono::steady_clock;

std::string default_worker_id() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return std::string(host) + ":" + std::to_string(getpid()) + ":worker";
}

struct FarmWorker::Impl {
  Impl(ZmqContext& context, FarmWorkerSettings s, SimulatorFactory f)
      : dealer(native(context), zmq::socket_type::dealer),
        wake_in(native(context), zmq::socket_type::pair),
        wake_out(native(context), zmq::socket_type::pair),
        settings(std::move(s)),
        factory(std::move(f)) {
    // Simulation threads poke wake_out when an outcome is ready, so the loop sends it at once
    // instead of at its next poll timeout.
    // A serial, not the address: a worker that rejoins (its coordinator restarted, or its
    // heartbeats lost) builds a new Impl, often at the old one's address, before ZeroMQ has
    // released the old name, and the bind failed with "Address already in use".
    static std::atomic<std::uint64_t> serial{0};
    const std::string wake = "inproc://sda-worker-wake-" + std::to_string(serial++);
    wake_in.bind(wake);
    wake_out.connect(wake);
    if (settings.worker_id.empty()) settings.worker_id = default_worker_id();
    if (settings.scene_dir.empty()) {
      settings.scene_dir = std::filesystem::temp_directory_path() / ("sda-worker-" + std::to_string(getpid()));
      own_scene_dir = true;
    }
    dealer.set(zmq::sockopt::routing_id, settings.worker_id);
    dealer.set(zmq::sockopt::linger, 0);
    // Larger frames are dropped by ZeroMQ before they are read: the biggest is a scene bundle.
    dealer.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(kMaxBundleBytes + (1u << 20)));
    if (settings.key) {
      dealer.set(zmq::sockopt::curve_serverkey, settings.key->server_public);
      dealer.set(zmq::sockopt::curve_publickey, settings.key->client_public);
      dealer.set(zmq::sockopt::curve_secretkey, settings.key->client_secret);
    }
    dealer.connect(settings.coordinator);
  }

  ~Impl() {
    pool.reset();  // its threads use the simulator and the scene
    simulator.reset();
    scene.reset();
    std::error_code ignored;  // the unpacked bundles go with the worker that made the folder
    if (own_scene_dir) std::filesystem::remove_all(settings.scene_dir, ignored);
  }

  void send(const char* type, const std::vector<std::uint8_t>& bytes) {
    const std::array<zmq::const_buffer, 2> frames{zmq::buffer(std::string_view(type)), zmq::buffer(bytes)};
    zmq::send_multipart(dealer, frames, zmq::send_flags::dontwait);  // a full queue drops; the next request resends
  }

  void request_work() {
    work_request_t m;
    m.utime = now_utime();
    m.farm_id = settings.farm_id;
    m.worker_id = settings.worker_id;
    m.seq = seq++;
    m.threads = settings.threads;
    m.free_slots = settings.threads - (pool ? pool->busy() : 0);
    m.scene_hash = scene_hash;
    m.engine = std::string(to_string(settings.engine));
    for (const auto& [job, plan] : plans) m.jobs.push_back(job);
    m.num_jobs = static_cast<std::int32_t>(m.jobs.size());
    send(kWorkRequest, encode(m));
    last_request = Clock::now();
  }

  void on_scene(const scene_blob_t& m) {
    if (m.farm_id != settings.farm_id) {
      ++counters.foreign;
      return;
    }
    if (m.hash == scene_hash) return;
    pool.reset();  // a new coordinator with another scene: what was running is for the old one
    scene = std::make_unique<Scene>(unpack_scene(from_wire(m), settings.scene_dir));
    simulator = factory(*scene);
    pool = std::make_unique<ThreadPoolDispatcher>(*simulator, settings.threads, [this] {
      std::lock_guard<std::mutex> lock(wake_mutex);  // a socket is not for several threads at once
      wake_out.send(zmq::message_t(), zmq::send_flags::dontwait);
    });
    scene_hash = m.hash;
    ++counters.scenes;
  }

  void on_job(const job_t& m) {
    if (m.farm_id != settings.farm_id || m.scene_hash != scene_hash || !pool) {
      ++counters.foreign;
      return;
    }
    Job job = from_wire(m);
    const int objects = static_cast<int>(scene->objects.size());
    if (job.active >= objects || job.configuration.objects.back() >= objects ||
        (!job.context.objects.empty() && job.context.objects.back() >= objects))
      throw WireError("job " + std::to_string(job.id) + " names objects the scene does not have");
    plans[job.id] = m.plan_id;
    if (settings.bounds && job.live_bounds) job.live_budget = settings.bounds->budget(m.plan_id, job.budget_offset);
    job.abandon = &abandoning;
    pool->submit(job);
    ++counters.jobs;
  }

  void receive_all() {
    for (;;) {
      std::vector<zmq::message_t> parts;
      if (!zmq::recv_multipart(dealer, std::back_inserter(parts), zmq::recv_flags::dontwait)) return;
      if (parts.size() != 2) {
        ++counters.malformed;
        continue;
      }
      const std::string type = parts[0].to_string();
      try {
        if (type == kSceneBlob)
          on_scene(decode<scene_blob_t>(parts[1].data(), parts[1].size(), "scene blob"));
        else if (type == kJob)
          on_job(decode<job_t>(parts[1].data(), parts[1].size(), "job"));
        else
          ++counters.malformed;
      } catch (const std::exception&) {  // WireError, or a scene that does not load
        ++counters.malformed;
      }
    }
  }

  // Stopping: running simulations end at their next check, and the coordinator hears that this
  // worker holds nothing and has no threads, so it leases the jobs again at once.
  void leave() {
    abandoning = true;
    pool.reset();
    plans.clear();
    work_request_t m;
    m.utime = now_utime();
    m.farm_id = settings.farm_id;
    m.worker_id = settings.worker_id;
    m.seq = seq++;
    m.threads = 0;
    m.free_slots = 0;
    m.scene_hash = scene_hash;
    m.engine = std::string(to_string(settings.engine));
    m.num_jobs = 0;
    dealer.set(zmq::sockopt::linger, 500);  // [ms] long enough for the goodbye to leave
    send(kWorkRequest, encode(m));
  }

  void send_outcomes() {
    bool sent = false;
    while (pool) {
      std::optional<Outcome> o = pool->try_take();
      if (!o) break;
      const std::string plan = plans[o->job_id];
      plans.erase(o->job_id);
      send(kOutcome, encode(to_wire(*o, {settings.farm_id, plan, seq++, now_utime()}, settings.worker_id)));
      ++counters.outcomes;
      sent = true;
    }
    if (sent) request_work();
  }

  zmq::socket_t dealer;
  zmq::socket_t wake_in, wake_out;
  std::mutex wake_mutex;
  FarmWorkerSettings settings;
  SimulatorFactory factory;
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulator> simulator;
  std::unique_ptr<ThreadPoolDispatcher> pool;  // destroyed before the simulator and scene it uses
  std::string scene_hash;
  bool own_scene_dir = false;                 // made here, so removed here
  std::map<std::int64_t, std::string> plans;  // job → plan id, for the outcome's header
  std::int64_t seq = 0;
  Clock::time_point last_request;
  FarmWorkerCounters counters;
  std::atomic<bool> abandoning{false};     // every job's Job::abandon
  std::atomic<int> busy{0};                // pool->busy() as of the last loop, for other threads
  std::atomic<std::int64_t> malformed{0};  // counters.malformed likewise
  std::atomic<std::int64_t> outcomes{0};   // counters.outcomes likewise
};

FarmWorker::FarmWorker(ZmqContext& context, FarmWorkerSettings settings, SimulatorFactory factory)
    : impl_(std::make_unique<Impl>(context, std::move(settings), std::move(factory))) {}

FarmWorker::~FarmWorker() = default;

void FarmWorker::run(const std::atomic<bool>& stop) {
  impl_->request_work();
  while (!stop) {
    std::array<zmq::pollitem_t, 2> items{
        {{impl_->dealer.handle(), 0, ZMQ_POLLIN, 0}, {impl_->wake_in.handle(), 0, ZMQ_POLLIN, 0}}};
    if (zmq_poll(items.data(), static_cast<int>(items.size()), 50) < 0 && zmq_errno() != EINTR) throw zmq::error_t();
    zmq::message_t poke;
    while (impl_->wake_in.recv(poke, zmq::recv_flags::dontwait)) {
    }
    impl_->receive_all();
    impl_->send_outcomes();
    impl_->busy = impl_->pool ? impl_->pool->busy() : 0;
    impl_->malformed = impl_->counters.malformed;
    impl_->outcomes = impl_->counters.outcomes;
    if (Clock::now() - impl_->last_request > std::chrono::duration<double>(impl_->settings.request_interval))
      impl_->request_work();
  }
  impl_->leave();
}

FarmWorkerCounters FarmWorker::counters() const { return impl_->counters; }

int FarmWorker::busy() const { return impl_->busy; }

std::int64_t FarmWorker::malformed() const { return impl_->malformed; }

std::int64_t FarmWorker::outcomes_sent() const { return impl_->outcomes; }

}  // namespace sda
