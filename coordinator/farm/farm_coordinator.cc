#include "coordinator/farm/farm_coordinator.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

#include "common/farm/control_plane.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/wire.h"
#include "common/util/periodic_thread.h"
#include "coordinator/farm/log_events.h"

namespace sda {
namespace {

std::string host_address() {
  ifaddrs* list = nullptr;
  std::string found = "127.0.0.1";
  if (getifaddrs(&list) != 0) return found;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET || !(a->ifa_flags & IFF_UP) || (a->ifa_flags & IFF_LOOPBACK))
      continue;
    char text[INET_ADDRSTRLEN];
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof text)) {
      found = text;
      break;
    }
  }
  freeifaddrs(list);
  return found;
}

// A cost the search holds as infinity while there is none.
std::optional<double> if_finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

}  // namespace

WarmStart FarmCoordinator::warm_start(const std::string& log_file) {
  WarmStart w;
  std::int64_t unauthenticated = 0;
  const std::vector<LoggedMessage> messages =
      read_log(log_file, settings_.work.key ? &*settings_.work.key : nullptr, unauthenticated);
  w.unauthenticated = static_cast<int>(unauthenticated);
  for (const LoggedMessage& event : messages) {
    if (event.channel != kCacheChannel) continue;
    std::optional<CacheEntry> m = decode_cache_entry(event.data, event.channel);
    if (!m) {
      ++w.malformed;
    } else if (m->scene_hash != scene_hash_) {
      ++w.other_scenes;
    } else {
      preloaded_.push_back({std::move(m->configuration), m->active, std::move(m->outcome)});
      ++w.entries;
    }
  }
  return w;
}

std::vector<std::pair<std::string, std::int64_t>> FarmCoordinator::refusals() const {
  std::vector<std::pair<std::string, std::int64_t>> all;
  for (const auto& [kind, n] : named_counters(dispatcher_.counters())) all.push_back({"work_plane_" + kind, n});
  all.push_back({"control_plane_malformed", bus_.malformed()});
  for (int r = 1; r < kSealRefusals; ++r) {
    const auto why = static_cast<SealRefusal>(r);
    all.push_back({"control_plane_unauthenticated_" + std::string(key_of(why)), bus_.refused(why)});
  }
  all.push_back({"control_plane_overflowed", bus_.overflowed()});
  return all;
}

std::string advertised(const std::string& endpoint) {
  for (const std::string wildcard : {"tcp://*:", "tcp://0.0.0.0:"})
    if (endpoint.rfind(wildcard, 0) == 0) return "tcp://" + host_address() + ":" + endpoint.substr(wildcard.size());
  return endpoint;
}

FarmCoordinator::FarmCoordinator(ZmqContext& context, LcmBus& bus, const Scene& scene, const SceneBundle& bundle,
                                 const PlannerSettings& planner, FarmCoordinatorSettings settings)
    : bus_(bus),
      scene_(scene),
      planner_(planner),
      settings_(std::move(settings)),
      dispatcher_(context, settings_.bind, bundle, settings_.work),
      scene_hash_(bundle.hash) {
  advertise_ = settings_.advertise.empty() ? advertised(dispatcher_.endpoint()) : settings_.advertise;
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  sender_id_ = std::string(host) + ":" + std::to_string(getpid()) + ":coordinator";
}

FarmCoordinator::~FarmCoordinator() = default;

void FarmCoordinator::heartbeat(std::int64_t seq, int in_flight) {
  Heartbeat m;
  m.header = {settings_.work.farm_id, settings_.work.plan_id, seq, now_utime()};
  m.sender_id = sender_id_;
  m.role = SenderRole::coordinator;
  m.work_endpoint = advertise_;
  m.busy = in_flight;
  // The work plane's refusals are counted on the planner's thread, and read here as of its last progress.
  m.refused = bus_.malformed() + bus_.unauthenticated() + bus_.overflowed() + work_refused_;
  m.engine = std::string(to_string(settings_.work.engine));
  publish(bus_, m);
}

WireHeader FarmCoordinator::next_header() {
  return {settings_.work.farm_id, settings_.work.plan_id, seq_++, now_utime()};
}

void FarmCoordinator::publish_progress(const PlanProgress& p) {
  Progress m;
  m.header = next_header();
  m.full_tree = p.full_tree;
  m.simulated = p.simulated;
  m.pruned = p.pruned;
  m.in_flight = p.in_flight;
  m.workers = dispatcher_.workers();
  m.best_cost = if_finite(p.best_cost);
  m.lower_bound = p.lower_bound;
  m.elapsed = p.elapsed;
  m.scene_name = scene_.name;
  publish(bus_, m);
}

void FarmCoordinator::publish_bound(double limit, double best) {
  Bound m;
  m.header = next_header();
  m.header.plan_id = dispatcher_.plan_id();  // the jobs' plan, a part's: the workers' live budgets are per plan
  m.limit = if_finite(limit);
  m.best = if_finite(best);
  m.top_k = planner_.top_k;
  publish(bus_, m);
}

void FarmCoordinator::publish_cache_entry(const Configuration& configuration, int active, const Outcome& outcome) {
  publish(bus_, CacheEntry{next_header(), scene_hash_, configuration, active, outcome});
}

void FarmCoordinator::publish_plan(const Plan& plan) {
  PlanSummary summary;
  summary.header = next_header();
  summary.scene_name = scene_.name;
  if (!plan.ranked.empty()) {
    for (const auto& step : plan.ranked[0].steps)
      summary.steps.push_back({scene_.objects[step.object].name, step.object, step.cost});
    summary.cost = plan.ranked[0].cost;
  }
  summary.status = plan.status;
  summary.lower_bound = plan.lower_bound;
  summary.simulated = plan.statistics.simulated;
  summary.full_tree = plan.statistics.full_tree;
  summary.wall_time = plan.wall_time;
  publish(bus_, summary);
}

Plan FarmCoordinator::plan(const Configuration& root) {
  seq_ = 0;
  if (dispatcher_.plan_id() != settings_.work.plan_id) dispatcher_.begin_plan(settings_.work.plan_id);
  Plan plan = search(root, dispatcher_, planner_, true);
  publish_plan(plan);
  return plan;
}

Plan FarmCoordinator::plan_part(const Configuration& root, JobDispatcher& through, const PlannerSettings& settings,
                                const std::string& part) {
  dispatcher_.begin_plan(settings_.work.plan_id + "/" + part);
  return search(root, through, settings, false);
}

Plan FarmCoordinator::search(const Configuration& root, JobDispatcher& through, const PlannerSettings& settings,
                             bool whole) {
  std::atomic<int> in_flight{0};  // as the planner last reported
  const PeriodicThread beat(settings_.heartbeat_interval, [&](std::int64_t beats) { heartbeat(beats, in_flight); });

  Planner planner(scene_, through, settings);
  if (whole)
    for (const auto& e : preloaded_) planner.preload(e.configuration, e.active, e.outcome);
  auto last_progress = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  planner.on_progress([&](const PlanProgress& p) {
    in_flight = static_cast<int>(p.in_flight);
    work_refused_ = dispatcher_.counters().refused();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress < std::chrono::seconds(1)) return;  // about once a second
    last_progress = now;
    publish_progress(p);
  });
  planner.on_bound([&](double limit, double best) { publish_bound(limit, best); });
  if (whole)  // a part's outcomes are of a pile with the others as context, not of a whole configuration
    planner.on_outcome([&](const Configuration& configuration, int active, const Outcome& outcome) {
      publish_cache_entry(configuration, active, outcome);
    });
  Plan plan = planner.plan(root);
  // The last progress holds the final counts, so that a status read from it (farm status, a
  // log) agrees with the report; the progress above is sent at most once a second.
  PlanProgress last;
  last.simulated = plan.statistics.simulated;
  last.pruned = plan.statistics.pruned();
  last.in_flight = 0;
  last.full_tree = plan.statistics.full_tree;
  last.best_cost = plan.ranked.empty() ? std::numeric_limits<double>::infinity() : plan.ranked.front().cost;
  last.lower_bound = plan.lower_bound;
  last.elapsed = plan.wall_time;
  publish_progress(last);
  return plan;
}

}  // namespace sda
