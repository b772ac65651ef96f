#include "common/farm/control_plane.h"

#include <cmath>
#include <limits>

#include "common/farm/wire.h"
#include "sda/bound_t.hpp"
#include "sda/cache_entry_t.hpp"
#include "sda/heartbeat_t.hpp"
#include "sda/plan_summary_t.hpp"
#include "sda/progress_t.hpp"

namespace sda {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The wire says "none" (or "infinite") with a negative number.
double or_negative(std::optional<double> v) { return v && std::isfinite(*v) ? *v : -1.0; }
std::optional<double> unless_negative(double v) { return v < 0 ? std::nullopt : std::optional<double>(v); }
double infinite_if_negative(double v) { return v < 0 ? kInfinity : v; }

heartbeat_t to_wire(const Heartbeat& h) {
  heartbeat_t m;
  stamp(m, h.header);
  m.sender_id = h.sender_id;
  m.role = h.role == SenderRole::coordinator ? heartbeat_t::ROLE_COORDINATOR
           : h.role == SenderRole::worker    ? heartbeat_t::ROLE_WORKER
                                             : 0;
  m.work_endpoint = h.work_endpoint;
  m.threads = h.threads;
  m.busy = h.busy;
  m.refused = h.refused;
  m.engine = h.engine;
  m.jobs = h.jobs;
  return m;
}

Heartbeat from_wire(const heartbeat_t& m) {
  Heartbeat h;
  h.header = header_of(m);
  h.sender_id = m.sender_id;
  if (m.role == heartbeat_t::ROLE_COORDINATOR) h.role = SenderRole::coordinator;
  if (m.role == heartbeat_t::ROLE_WORKER) h.role = SenderRole::worker;
  h.work_endpoint = m.work_endpoint;
  h.threads = m.threads;
  h.busy = m.busy;
  h.refused = m.refused;
  h.engine = m.engine;
  h.jobs = m.jobs;
  return h;
}

progress_t to_wire(const Progress& p) {
  progress_t m;
  stamp(m, p.header);
  m.full_tree = p.full_tree;
  m.simulated = p.simulated;
  m.pruned = p.pruned;
  m.in_flight = p.in_flight;
  m.workers = p.workers;
  m.best_cost = or_negative(p.best_cost);
  m.lower_bound = or_negative(p.lower_bound);
  m.elapsed = p.elapsed;
  m.scene_name = p.scene_name;
  return m;
}

Progress from_wire(const progress_t& m) {
  Progress p;
  p.header = header_of(m);
  p.full_tree = m.full_tree;
  p.simulated = m.simulated;
  p.pruned = m.pruned;
  p.in_flight = m.in_flight;
  p.workers = m.workers;
  p.best_cost = unless_negative(m.best_cost);
  p.lower_bound = infinite_if_negative(m.lower_bound);
  p.elapsed = m.elapsed;
  p.scene_name = m.scene_name;
  return p;
}

bound_t to_wire(const Bound& b) {
  bound_t m;
  stamp(m, b.header);
  m.limit = or_negative(b.limit);
  m.best = or_negative(b.best);
  m.top_k = b.top_k;
  return m;
}

Bound from_wire(const bound_t& m) {
  Bound b;
  b.header = header_of(m);
  b.limit = unless_negative(m.limit);
  b.best = unless_negative(m.best);
  b.top_k = m.top_k;
  return b;
}

plan_summary_t to_wire(const PlanSummary& s) {
  plan_summary_t m;
  stamp(m, s.header);
  m.scene_name = s.scene_name;
  for (const PlanSummary::Step& step : s.steps) {
    m.object_names.push_back(step.object_name);
    m.objects.push_back(step.object);
    m.step_costs.push_back(step.cost);
  }
  m.num_steps = static_cast<std::int32_t>(s.steps.size());
  m.cost = or_negative(s.cost);
  m.status = s.status ? std::string(to_string(*s.status)) : "";
  m.lower_bound = or_negative(s.lower_bound);
  m.simulated = s.simulated;
  m.full_tree = s.full_tree;
  m.wall_time = s.wall_time;
  return m;
}

PlanSummary from_wire(const plan_summary_t& m) {
  PlanSummary s;
  s.header = header_of(m);
  s.scene_name = m.scene_name;
  // The generated decoder sizes every array by num_steps: they have the same length.
  for (std::size_t i = 0; i < m.object_names.size(); ++i)
    s.steps.push_back({m.object_names[i], m.objects[i], m.step_costs[i]});
  s.cost = unless_negative(m.cost);
  s.status = parse_plan_status(m.status);
  s.lower_bound = infinite_if_negative(m.lower_bound);
  s.simulated = m.simulated;
  s.full_tree = m.full_tree;
  s.wall_time = m.wall_time;
  return s;
}

cache_entry_t to_wire(const CacheEntry& e) {
  cache_entry_t m;
  stamp(m, e.header);
  m.scene_hash = e.scene_hash;
  m.configuration = to_wire(e.configuration);
  m.active = e.active;
  m.outcome = to_wire(e.outcome, {e.header.farm_id, e.header.plan_id, 0, e.header.utime}, e.outcome.worker);
  return m;
}

// Throws WireError when the configuration or the outcome does not validate.
CacheEntry from_wire(const cache_entry_t& m) {
  CacheEntry e;
  e.header = header_of(m);
  e.scene_hash = m.scene_hash;
  e.configuration = sda::from_wire(m.configuration, "cache entry");
  require_active_in(e.configuration, m.active, "cache entry");
  e.active = m.active;
  e.outcome = sda::from_wire(m.outcome);
  return e;
}

template <class Message, class Domain>
void subscribe_as(LcmBus& bus, const char* channel, std::function<void(const Domain&)> handler) {
  bus.subscribe<Message>(channel, [handler = std::move(handler)](const Message& m) { handler(from_wire(m)); });
}

template <class Message>
auto decode_as(const std::vector<std::uint8_t>& bytes, const std::string& channel)
    -> std::optional<decltype(from_wire(std::declval<Message>()))> {
  try {
    return from_wire(decode<Message>(bytes.data(), bytes.size(), channel.c_str()));
  } catch (const WireError&) {
    return std::nullopt;
  }
}

}  // namespace

void publish(LcmBus& bus, const Heartbeat& message) { bus.publish(kHeartbeatChannel, to_wire(message)); }
void publish(LcmBus& bus, const Progress& message) { bus.publish(kProgressChannel, to_wire(message)); }
void publish(LcmBus& bus, const Bound& message) { bus.publish(kBoundChannel, to_wire(message)); }
void publish(LcmBus& bus, const PlanSummary& message) { bus.publish(kPlanChannel, to_wire(message)); }
void publish(LcmBus& bus, const CacheEntry& message) { bus.publish(kCacheChannel, to_wire(message)); }

void on_heartbeat(LcmBus& bus, std::function<void(const Heartbeat&)> handler) {
  subscribe_as<heartbeat_t>(bus, kHeartbeatChannel, std::move(handler));
}
void on_progress(LcmBus& bus, std::function<void(const Progress&)> handler) {
  subscribe_as<progress_t>(bus, kProgressChannel, std::move(handler));
}
void on_bound(LcmBus& bus, std::function<void(const Bound&)> handler) {
  subscribe_as<bound_t>(bus, kBoundChannel, std::move(handler));
}
void on_plan_summary(LcmBus& bus, std::function<void(const PlanSummary&)> handler) {
  subscribe_as<plan_summary_t>(bus, kPlanChannel, std::move(handler));
}

std::optional<Heartbeat> decode_heartbeat(const std::vector<std::uint8_t>& bytes, const std::string& channel) {
  return decode_as<heartbeat_t>(bytes, channel);
}
std::optional<Progress> decode_progress(const std::vector<std::uint8_t>& bytes, const std::string& channel) {
  return decode_as<progress_t>(bytes, channel);
}
std::optional<Bound> decode_bound(const std::vector<std::uint8_t>& bytes, const std::string& channel) {
  return decode_as<bound_t>(bytes, channel);
}
std::optional<PlanSummary> decode_plan_summary(const std::vector<std::uint8_t>& bytes, const std::string& channel) {
  return decode_as<plan_summary_t>(bytes, channel);
}

std::optional<CacheEntry> decode_cache_entry(const std::vector<std::uint8_t>& bytes, const std::string& channel) {
  return decode_as<cache_entry_t>(bytes, channel);
}

}  // namespace sda
