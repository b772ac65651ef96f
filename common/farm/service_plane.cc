#include "common/farm/service_plane.h"

#include <algorithm>
#include <set>

#include "common/farm/lcm_bus.h"
#include "common/farm/wire.h"
#include "sda/plan_reply_t.hpp"
#include "sda/plan_request_t.hpp"

namespace sda {
namespace {

// The wire says "none" (or, for a bound, "infinite") with a negative number. A cost keeps its
// infinity (LCM carries it as it is): a removal that cannot be done is not one not simulated.
double or_negative(double v) { return std::isfinite(v) ? v : -1.0; }
double nan_negative(double v) { return std::isnan(v) ? -1.0 : v; }

void require_name(const std::string& value, const std::string& field, bool may_be_empty = true) {
  if (!may_be_empty && value.empty()) throw WireError(field + " is empty");
  if (value.size() > kMaxRequestName)
    throw WireError(field + " is " + std::to_string(value.size()) + " bytes long (at most " +
                    std::to_string(kMaxRequestName) + ")");
}

template <class Count, class... Lists>
void require_counts(Count count, const std::string& what, const Lists&... lists) {
  if (count < 0 || ((lists.size() != static_cast<std::size_t>(count)) || ...))
    throw WireError(what + ": counts disagree");
}

plan_request_t to_wire(const PlanRequest& r) {
  plan_request_t m;
  stamp(m, r.header);
  m.client_id = r.client_id;
  m.scene_hash = r.scene_hash;
  if (r.scene) {  // the scene's fields as a worker's scene blob has them
    scene_blob_t blob = sda::to_wire(*r.scene, r.header);
    m.scene_name = std::move(blob.name);
    m.scene_yaml = std::move(blob.yaml);
    m.files = std::move(blob.files);
  }
  m.num_files = static_cast<std::int32_t>(m.files.size());
  for (const auto& [name, pose] : r.perceived) {
    m.object_names.push_back(name);
    m.poses.push_back(sda::to_wire(pose));
  }
  m.num_poses = static_cast<std::int32_t>(m.poses.size());
  m.settle = r.settle ? 1 : 0;
  m.policy = r.policy;
  m.time_limit = r.time_limit;
  m.gap = r.gap;
  m.engine = r.engine;
  return m;
}

// Throws WireError naming the field.
PlanRequest from_wire(const plan_request_t& m) {
  PlanRequest r;
  r.header = header_of(m);
  r.client_id = m.client_id;
  require_name(m.plan_id, "plan_id (the request id)", false);
  require_name(m.client_id, "client_id");
  require_name(m.policy, "policy");
  require_name(m.engine, "engine");
  if (m.scene_hash.empty() || m.scene_hash.size() > 64) throw WireError("scene_hash must be 1 to 64 characters");
  r.scene_hash = m.scene_hash;
  require_counts(m.num_files, "files", m.files);
  if (!m.scene_yaml.empty()) {
    scene_blob_t blob;
    blob.hash = m.scene_hash;
    blob.name = m.scene_name;
    blob.yaml = m.scene_yaml;
    blob.num_files = m.num_files;
    blob.files = m.files;
    r.scene = from_wire(blob);  // sizes; unpack_scene checks the hash, paths and caps
  } else if (m.num_files > 0) {
    throw WireError("files come with scene_yaml: without it the scene is one already sent");
  }
  require_counts(m.num_poses, "poses", m.object_names, m.poses);
  if (static_cast<std::size_t>(m.num_poses) > kMaxRequestPoses)
    throw WireError("num_poses is " + std::to_string(m.num_poses) + " (at most " + std::to_string(kMaxRequestPoses) +
                    ")");
  std::set<std::string> named;
  for (std::size_t i = 0; i < m.poses.size(); ++i) {
    const std::string field = "object_names[" + std::to_string(i) + "]";
    require_name(m.object_names[i], field, false);
    if (!named.insert(m.object_names[i]).second) throw WireError(field + " '" + m.object_names[i] + "' is named twice");
    const std::optional<Pose> pose = sda::from_wire(m.poses[i]);
    if (!pose) throw WireError("poses[" + std::to_string(i) + "] is not finite or not a rotation");
    r.perceived.emplace_back(m.object_names[i], *pose);
  }
  if (m.settle != 0 && m.settle != 1) throw WireError("settle must be 0 or 1");
  r.settle = m.settle == 1;
  r.policy = m.policy;
  if (!std::isfinite(m.time_limit) || m.time_limit < 0) throw WireError("time_limit must be a finite number ≥ 0");
  if (std::isnan(m.gap)) throw WireError("gap is not a number");
  r.time_limit = m.time_limit;
  r.gap = m.gap;
  r.engine = m.engine;
  return r;
}

constexpr std::pair<PlanReply::Status, const char*> kStatuses[] = {
    {PlanReply::Status::planned, "planned"},
    {PlanReply::Status::nothing_removable, "nothing_removable"},
    {PlanReply::Status::error, "error"}};

plan_reply_t to_wire(const PlanReply& r) {
  plan_reply_t m;
  stamp(m, r.header);
  m.client_id = r.client_id;
  m.status = std::string(to_string(r.status));
  m.error = r.error;
  m.scene_hash = r.scene_hash;
  m.engine = r.engine;
  m.policy = r.policy;
  for (const auto& c : r.choices) {
    m.choices.push_back(c.object);
    m.choice_costs.push_back(nan_negative(c.predicted));
    m.choice_grasps.push_back(c.grasp);
  }
  m.num_choices = static_cast<std::int32_t>(m.choices.size());
  for (const auto& s : r.order) {
    m.order.push_back(s.object);
    m.step_costs.push_back(nan_negative(s.cost));
  }
  m.num_steps = static_cast<std::int32_t>(m.order.size());
  m.plan_status = r.plan_status ? std::string(to_string(*r.plan_status)) : "";
  m.lower_bound = or_negative(r.lower_bound);
  m.gap = or_negative(r.gap);
  for (const auto& l : r.left) {
    m.left_objects.push_back(l.object);
    m.left_statuses.push_back(l.status);
    m.left_messages.push_back(l.message);
  }
  m.num_left = static_cast<std::int32_t>(m.left_objects.size());
  m.simulations = r.simulations;
  m.reused = r.reused;
  m.planning_time = r.planning_time;
  return m;
}

// A negative number on the wire: "not known" (NaN) or, where `infinite` says so, infinity.
double from_negative(double v, double negative) { return v < 0 ? negative : v; }

PlanReply from_wire(const plan_reply_t& m) {
  PlanReply r;
  r.header = header_of(m);
  r.client_id = m.client_id;
  const auto* status =
      std::find_if(std::begin(kStatuses), std::end(kStatuses), [&](const auto& s) { return m.status == s.second; });
  if (status == std::end(kStatuses)) throw WireError("reply status '" + m.status + "' is not one this build knows");
  r.status = status->first;
  r.error = m.error;
  r.scene_hash = m.scene_hash;
  r.engine = m.engine;
  r.policy = m.policy;
  require_counts(m.num_choices, "reply choices", m.choices, m.choice_costs, m.choice_grasps);
  for (std::size_t i = 0; i < m.choices.size(); ++i)
    r.choices.push_back({m.choices[i], from_negative(m.choice_costs[i], NAN), m.choice_grasps[i]});
  require_counts(m.num_steps, "reply order", m.order, m.step_costs);
  for (std::size_t i = 0; i < m.order.size(); ++i) r.order.push_back({m.order[i], from_negative(m.step_costs[i], NAN)});
  if (!m.plan_status.empty()) {
    r.plan_status = parse_plan_status(m.plan_status);
    if (!r.plan_status) throw WireError("reply plan_status '" + m.plan_status + "' is not one this build knows");
  }
  // With a search, a negative bound or gap is infinite (nothing finite found, or proven none).
  const double none = r.plan_status ? INFINITY : NAN;
  r.lower_bound = from_negative(m.lower_bound, none);
  r.gap = from_negative(m.gap, none);
  require_counts(m.num_left, "reply left", m.left_objects, m.left_statuses, m.left_messages);
  for (std::size_t i = 0; i < m.left_objects.size(); ++i)
    r.left.push_back({m.left_objects[i], m.left_statuses[i], m.left_messages[i]});
  r.simulations = m.simulations;
  r.reused = m.reused;
  r.planning_time = m.planning_time;
  return r;
}

}  // namespace

std::string_view to_string(PlanReply::Status status) {
  for (const auto& [s, name] : kStatuses)
    if (s == status) return name;
  return "error";
}

void publish(LcmBus& bus, const PlanRequest& request) { bus.publish(kRequestChannel, to_wire(request)); }
void publish(LcmBus& bus, const PlanReply& reply) { bus.publish(kReplyChannel, to_wire(reply)); }

namespace {

ArrivedRequest arrived_from(const plan_request_t& m) {
  ArrivedRequest arrived;
  arrived.header = header_of(m);
  arrived.header.farm_id = arrived.header.farm_id.substr(0, kMaxRequestName);
  arrived.header.plan_id = arrived.header.plan_id.substr(0, kMaxRequestName);
  arrived.client_id = m.client_id.substr(0, kMaxRequestName);
  try {
    arrived.request = from_wire(m);
  } catch (const WireError& e) {
    arrived.error = e.what();
  }
  return arrived;
}

}  // namespace

void on_request(LcmBus& bus, std::function<void(const ArrivedRequest&)> handler) {
  bus.subscribe<plan_request_t>(kRequestChannel,
                                [handler = std::move(handler)](const plan_request_t& m) { handler(arrived_from(m)); });
}

void on_reply(LcmBus& bus, std::function<void(const PlanReply&)> handler) {
  bus.subscribe<plan_reply_t>(kReplyChannel, [handler = std::move(handler)](const plan_reply_t& m) {
    handler(from_wire(m));  // a WireError is counted by the bus as malformed
  });
}

ArrivedRequest decode_request(const std::uint8_t* bytes, std::size_t size) {
  return arrived_from(decode<plan_request_t>(bytes, size, kRequestChannel));
}

PlanReply decode_reply(const std::uint8_t* bytes, std::size_t size) {
  return from_wire(decode<plan_reply_t>(bytes, size, kReplyChannel));
}

std::vector<std::uint8_t> encode_request(const PlanRequest& request) { return encode(to_wire(request)); }
std::vector<std::uint8_t> encode_reply(const PlanReply& reply) { return encode(to_wire(reply)); }

}  // namespace sda
