#include "coordinator/farm/zmq_dispatcher.h"

#include "common/farm/zap_handler.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <map>
#include <set>

#include "common/farm/wire.h"
#include "common/farm/zmq_native.h"

namespace sda {

using Clock = std::chrono::steady_clock;

struct ZmqDispatcher::Impl {
  struct Worker {
    int threads = 0;          // simulations it runs at once; its free slots are threads − jobs.size()
    std::string scene;        // the scene hash it holds, by its own word
    bool sent_scene = false;  // this coordinator's scene is on its way to it, or there
    Clock::time_point last_seen;
    std::set<std::int64_t> jobs;
  };
  struct Out {
    Job job;
    std::string worker;
    Clock::time_point sent, deadline;
  };
  // A job sent this long before a work request that does not list it was lost.
  static constexpr double kReconcileGrace = 1.0;  // [s]

  Impl(ZmqContext& context, const std::string& endpoint, SceneBundle bundle, WorkPlaneSettings s)
      : native_context(native(context)),
        router(native_context, zmq::socket_type::router),
        scene(std::move(bundle)),
        settings(std::move(s)) {
    router.set(zmq::sockopt::router_mandatory, 1);  // a send to a vanished worker fails, never vanishes
    router.set(zmq::sockopt::linger, 0);
    // Workers send requests and outcomes, a few kB each: a larger frame is dropped unread.
    router.set(zmq::sockopt::maxmsgsize, static_cast<std::int64_t>(16u << 20));
    if (settings.key) {
      zap = std::make_unique<ZapHandler>(context, settings.key->client_public);
      router.set(zmq::sockopt::zap_domain, "sda");
      router.set(zmq::sockopt::curve_server, 1);
      router.set(zmq::sockopt::curve_secretkey, settings.key->server_secret);
    }
    router.bind(endpoint);
    // Connections ZeroMQ closes are counted: a peer that left, or one whose frame was over the
    // size limit (ZeroMQ drops the frame and the connection, and says no more).
    static std::atomic<std::uint64_t> serial{0};
    const std::string watch = "inproc://sda-router-monitor-" + std::to_string(serial++);
    if (zmq_socket_monitor(router.handle(), watch.c_str(), ZMQ_EVENT_DISCONNECTED) != 0) throw zmq::error_t();
    monitor.connect(watch);
    blob = encode(to_wire(scene, header()));
  }

  void count_closed_connections() {
    for (;;) {
      std::vector<zmq::message_t> parts;
      if (!zmq::recv_multipart(monitor, std::back_inserter(parts), zmq::recv_flags::dontwait)) return;
      std::uint16_t event = 0;
      if (!parts.empty() && parts[0].size() >= sizeof event) std::memcpy(&event, parts[0].data(), sizeof event);
      if (event == ZMQ_EVENT_DISCONNECTED) ++counters.connections_closed;
    }
  }

  WireHeader header() { return {settings.farm_id, settings.plan_id, seq++, now_utime()}; }

  bool send(const std::string& identity, const char* type, const std::vector<std::uint8_t>& bytes) {
    const std::array<zmq::const_buffer, 3> frames{zmq::buffer(identity), zmq::buffer(std::string_view(type)),
                                                  zmq::buffer(bytes)};
    try {
      return zmq::send_multipart(router, frames, zmq::send_flags::dontwait).has_value();
    } catch (const zmq::error_t&) {
      return false;  // EHOSTUNREACH: the worker is gone
    }
  }

  void receive_all() {
    count_closed_connections();
    for (;;) {
      std::vector<zmq::message_t> parts;
      if (!zmq::recv_multipart(router, std::back_inserter(parts), zmq::recv_flags::dontwait)) return;
      if (parts.size() != 3) {
        ++counters.malformed;
        continue;
      }
      const std::string identity = parts[0].to_string(), type = parts[1].to_string();
      try {
        if (type == kWorkRequest)
          on_request(identity, decode<work_request_t>(parts[2].data(), parts[2].size(), "work request"));
        else if (type == kOutcome)
          on_outcome(identity, decode<outcome_t>(parts[2].data(), parts[2].size(), "outcome"));
        else
          ++counters.malformed;
      } catch (const WireError&) {
        ++counters.malformed;
      }
    }
  }

  void on_request(const std::string& identity, const work_request_t& m) {
    if (m.farm_id != settings.farm_id) {
      ++counters.foreign;
      return;
    }
    if (m.engine != to_string(settings.engine)) {  // one plan, one engine: never registered, never sent a job
      ++counters.other_engine;
      return;
    }
    if (m.threads == 0 && m.num_jobs == 0) {  // a worker leaving (FarmWorker::leave): its jobs go back now
      leaving(identity);
      return;
    }
    Worker& w = workers[identity];
    // Free slots are counted here, from the jobs this coordinator has out at the worker: the
    // worker's own count misses jobs still on their way, and would have it sent too many.
    w.threads = std::max(0, static_cast<int>(m.threads));
    // Reconcile: a job sent to this worker well before it wrote this request, that it does not
    // hold, was lost on the way (or in it): give it to the queue again.
    if (m.num_jobs < 0 || m.jobs.size() != static_cast<std::size_t>(m.num_jobs)) return;
    const std::set<std::int64_t> held(m.jobs.begin(), m.jobs.end());
    const auto now = Clock::now();
    for (auto job = w.jobs.begin(); job != w.jobs.end();) {
      auto it = out.find(*job);
      if (it != out.end() && !held.count(*job) && now - it->second.sent > seconds(kReconcileGrace)) {
        lost_at[*job].insert(identity);
        queue.push_front(std::move(it->second.job));
        out.erase(it);
        job = w.jobs.erase(job);
        ++counters.requeued;
      } else {
        ++job;
      }
    }
    w.scene = m.scene_hash;
    w.last_seen = Clock::now();
  }

  void on_outcome(const std::string& identity, const outcome_t& m) {
    if (m.farm_id == settings.farm_id && earlier_plans.count(m.plan_id)) {  // a part's late outcome
      ++counters.stale;
      return;
    }
    if (m.farm_id != settings.farm_id || m.plan_id != settings.plan_id) {
      ++counters.foreign;
      return;
    }
    if (auto w = workers.find(identity); w != workers.end()) w->second.last_seen = Clock::now();
    auto it = out.find(m.job_id);
    if (it == out.end()) {
      ++(finished.count(m.job_id) ? counters.duplicates : counters.stale);
      return;
    }
    if (identity != it->second.worker) {  // learning a job id from the control plane is not enough
      ++counters.not_leased;
      return;
    }
    Outcome o = from_wire(m);  // may throw WireError: then the job stays out and its lease redoes it
    if (!plausible(o, it->second.job)) {
      ++counters.implausible;
      return;
    }
    if (auto w = workers.find(it->second.worker); w != workers.end()) w->second.jobs.erase(m.job_id);
    out.erase(it);
    finished.insert(m.job_id);
    ++counters.outcomes;
    done.push_back(std::move(o));
  }

  // What any simulation of `job` returns: the configuration's other objects, in the child or,
  // with finite drops, fallen out; and on the volume costs at least 1 when any are left (each
  // passive object sweeps at least its own volume).
  static bool plausible(const Outcome& o, const Job& job) {
    if (!o.dropped.empty() && job.drops != DropPolicy::finite) return false;
    std::vector<int> accounted = o.child.objects;
    for (const Drop& d : o.dropped) accounted.push_back(d.object);
    std::sort(accounted.begin(), accounted.end());
    if (accounted != without(job.configuration, job.active).objects) return false;
    if (o.status != OutcomeStatus::ok) return true;  // a budget-stopped cost is a partial one
    if (o.child.objects.empty()) return true;
    constexpr double kRounding = 1e-6;
    return o.costs.swept_volume >= 1 - kRounding && o.costs.weighted_swept_volume >= 1 - kRounding;
  }

  void dispatch() {
    for (auto& [identity, w] : workers) {
      while (static_cast<int>(w.jobs.size()) < w.threads && !queue.empty()) {
        if (w.scene != scene.hash && !w.sent_scene) {
          if (!send(identity, kSceneBlob, blob)) break;
          w.sent_scene = true;  // a request written before it arrives still says "no scene"
          ++counters.scenes_sent;
        }
        // The highest-priority job this worker may take: a job that hung or vanished at a worker
        // goes to another one, unless every live worker has lost it (a farm of one must go on).
        auto best = queue.end();
        for (auto it = queue.begin(); it != queue.end(); ++it)
          if ((best == queue.end() || it->priority > best->priority) &&
              (!lost_by(it->id, identity) || lost_by_all(it->id)))
            best = it;
        if (best == queue.end()) break;
        Job job = *best;
        if (!send(identity, kJob, encode(to_wire(job, header(), scene.hash)))) break;
        queue.erase(best);
        w.jobs.insert(job.id);
        out[job.id] = {std::move(job), identity, Clock::now(), Clock::now() + seconds(settings.job_deadline)};
        ++counters.jobs_sent;
      }
    }
  }

  void leaving(const std::string& identity) {
    auto w = workers.find(identity);
    if (w == workers.end()) return;
    for (std::int64_t job : w->second.jobs)
      if (auto it = out.find(job); it != out.end()) {
        lost_at[job].insert(identity);
        queue.push_front(std::move(it->second.job));
        out.erase(it);
        ++counters.requeued;
      }
    workers.erase(w);
  }

  // Jobs whose lease ran out, or whose worker fell silent, go back to the queue.
  void expire() {
    const auto now = Clock::now();
    for (auto w = workers.begin(); w != workers.end();) {
      if (now - w->second.last_seen > seconds(settings.worker_silence))
        w = workers.erase(w);
      else
        ++w;
    }
    for (auto it = out.begin(); it != out.end();) {
      const bool gone = !workers.count(it->second.worker);
      if (gone || now > it->second.deadline) {
        if (!gone) workers[it->second.worker].jobs.erase(it->first);
        lost_at[it->first].insert(it->second.worker);
        queue.push_front(std::move(it->second.job));
        it = out.erase(it);
        ++counters.requeued;
      } else {
        ++it;
      }
    }
  }

  bool lost_by(std::int64_t job, const std::string& worker) const {
    auto it = lost_at.find(job);
    return it != lost_at.end() && it->second.count(worker);
  }

  bool lost_by_all(std::int64_t job) const {
    for (const auto& [identity, w] : workers)
      if (!lost_by(job, identity)) return false;
    return true;
  }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  zmq::context_t& native_context;
  std::unique_ptr<ZapHandler> zap;  // before the router: it must outlive the handshakes it answers
  zmq::socket_t router;
  zmq::socket_t monitor{native_context, zmq::socket_type::pair};  // the router's DISCONNECTED events
  SceneBundle scene;
  std::vector<std::uint8_t> blob;
  WorkPlaneSettings settings;
  std::int64_t seq = 0;
  std::map<std::string, Worker> workers;
  std::deque<Job> queue;
  std::map<std::int64_t, Out> out;
  std::set<std::int64_t> finished;
  std::set<std::string> earlier_plans;                    // begin_plan's: one per independent pile
  std::map<std::int64_t, std::set<std::string>> lost_at;  // job → workers it was lost at
  std::deque<Outcome> done;
  WorkPlaneCounters counters;
};

ZmqDispatcher::ZmqDispatcher(ZmqContext& context, const std::string& endpoint, SceneBundle scene,
                             WorkPlaneSettings settings)
    : impl_(std::make_unique<Impl>(context, endpoint, std::move(scene), std::move(settings))) {}

ZmqDispatcher::~ZmqDispatcher() = default;

void ZmqDispatcher::submit(const Job& job) {
  impl_->queue.push_back(job);
  impl_->receive_all();
  impl_->dispatch();
}

std::optional<Outcome> ZmqDispatcher::wait_any_for(double seconds) {
  const auto until = Clock::now() + Impl::seconds(seconds);
  for (;;) {
    if (!impl_->done.empty()) {
      Outcome o = std::move(impl_->done.front());
      impl_->done.pop_front();
      return o;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    zmq::pollitem_t item{impl_->router.handle(), 0, ZMQ_POLLIN, 0};
    // A signal interrupts the poll (EINTR): the caller decides what it means, at its next check.
    if (zmq_poll(&item, 1, std::min<long>(100, left.count())) < 0 && zmq_errno() != EINTR) throw zmq::error_t();
    impl_->receive_all();
    impl_->expire();
    impl_->dispatch();
  }
}

void ZmqDispatcher::begin_plan(std::string plan_id) {
  abandon();
  impl_->done.clear();  // received for the plan before, never asked for
  impl_->finished.clear();
  impl_->lost_at.clear();
  impl_->earlier_plans.insert(impl_->settings.plan_id);
  impl_->earlier_plans.erase(plan_id);
  impl_->settings.plan_id = std::move(plan_id);
}

int ZmqDispatcher::abandon() {
  int n = cancel_queued();
  for (auto& [identity, w] : impl_->workers) w.jobs.clear();
  n += static_cast<int>(impl_->out.size());
  impl_->counters.abandoned += static_cast<std::int64_t>(impl_->out.size());
  impl_->out.clear();
  return n;
}

int ZmqDispatcher::cancel_queued() {
  const int n = static_cast<int>(impl_->queue.size());
  impl_->queue.clear();
  return n;
}

int ZmqDispatcher::capacity() const {
  int total = 0;
  for (const auto& [id, w] : impl_->workers) total += w.threads;
  return total;
}

const std::string& ZmqDispatcher::plan_id() const { return impl_->settings.plan_id; }
std::string ZmqDispatcher::endpoint() const { return impl_->router.get(zmq::sockopt::last_endpoint); }
WorkPlaneCounters ZmqDispatcher::counters() const {
  WorkPlaneCounters c = impl_->counters;
  if (impl_->zap) c.handshakes_refused = impl_->zap->refused();
  return c;
}

std::vector<std::pair<std::string, std::int64_t>> named_counters(const WorkPlaneCounters& c) {
  return {
      {"jobs_sent", c.jobs_sent},     {"outcomes", c.outcomes},         {"redone", c.requeued},
      {"abandoned", c.abandoned},     {"duplicate", c.duplicates},      {"stale", c.stale},
      {"foreign", c.foreign},         {"malformed", c.malformed},       {"not_leased", c.not_leased},
      {"implausible", c.implausible}, {"other_engine", c.other_engine}, {"handshakes_refused", c.handshakes_refused}};
}
int ZmqDispatcher::workers() const { return static_cast<int>(impl_->workers.size()); }

}  // namespace sda
