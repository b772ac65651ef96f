#include "apps/cli/service_client.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/farm/lcm_bus.h"
#include "common/farm/wire.h"

namespace sda::cli {
namespace {

std::string this_client() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return std::string(host[0] ? host : "localhost") + ":" + std::to_string(getpid()) + ":client";
}

// The scene's object index of each name the service gave; throws naming one it lacks.
int index_of(const Scene& scene, const std::string& name) {
  const int index = scene.object_index(name);
  if (index < 0) throw std::runtime_error("the service's reply names '" + name + "', not an object of " + scene.name);
  return index;
}

class ServicePolicy final : public Policy {
 public:
  ServicePolicy(ServiceClient& client, const Scene& scene, SceneBundle bundle, ServiceAsk ask, PolicyKind kind)
      : client_(client), scene_(scene), bundle_(std::move(bundle)), ask_(std::move(ask)), kind_(kind) {}

  Decision decide(const Configuration& perceived, bool) override {
    PlanRequest request;
    for (std::size_t i = 0; i < perceived.objects.size(); ++i)
      request.perceived.emplace_back(scene_.objects[static_cast<std::size_t>(perceived.objects[i])].name,
                                     perceived.poses[i]);
    request.settle = false;  // the closed loop has let the perception come to rest
    request.policy = ask_.policy;
    request.time_limit = ask_.time_limit;
    request.gap = ask_.gap;
    request.engine = ask_.engine;
    const PlanReply reply = client_.ask(request, bundle_, ask_.time_limit + ask_.timeout);
    if (reply.status == PlanReply::Status::error) throw std::runtime_error("the service refused: " + reply.error);
    Decision d;
    for (const auto& c : reply.choices) {
      const int object = index_of(scene_, c.object);
      d.preference.push_back(object);
      if (!std::isnan(c.predicted)) d.predicted[object] = c.predicted;
      if (!c.grasp.empty()) d.grasps[object] = c.grasp;
    }
    for (const auto& s : reply.order) {
      d.order.push_back(index_of(scene_, s.object));
      d.order_predicted.push_back(s.cost);
    }
    d.status = reply.plan_status;
    d.lower_bound = reply.lower_bound;
    d.gap = reply.gap;
    d.planning_time = reply.planning_time;
    d.simulations = reply.simulations;
    d.reused = reply.reused;
    return d;
  }
  PolicyKind kind() const override { return kind_; }

 private:
  ServiceClient& client_;
  const Scene& scene_;
  SceneBundle bundle_;
  ServiceAsk ask_;
  PolicyKind kind_;
};

// JSON has no infinity nor NaN: null.
nlohmann::ordered_json number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

}  // namespace

ServiceClient::ServiceClient(const std::string& lcm_url, const std::optional<FarmKey>& key, const std::string& farm_id)
    : bus_(std::make_unique<LcmBus>(lcm_url)), farm_id_(farm_id), client_id_(this_client()) {
  if (key) bus_->authenticate_with(*key);
  on_reply(*bus_, [this](const PlanReply& reply) {
    if (reply.header.farm_id == farm_id_ && reply.client_id == client_id_ && reply.header.plan_id == awaited_)
      arrived_ = reply;
  });
}

ServiceClient::~ServiceClient() = default;

std::optional<PlanReply> ServiceClient::wait_for(const std::string& request_id, double timeout) {
  awaited_ = request_id;
  arrived_.reset();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (!arrived_ && std::chrono::steady_clock::now() < deadline) bus_->handle(50);
  awaited_.clear();
  return std::move(arrived_);
}

PlanReply ServiceClient::ask(PlanRequest request, const SceneBundle& scene, double timeout) {
  request.client_id = client_id_;
  request.scene_hash = scene.hash;
  for (int attempt = 0;; ++attempt) {
    const bool sent = std::find(sent_.begin(), sent_.end(), scene.hash) != sent_.end();
    if (sent)
      request.scene.reset();
    else
      request.scene = scene;
    request.header = {farm_id_, client_id_ + "/" + std::to_string(seq_), seq_, now_utime()};
    ++seq_;
    publish(*bus_, request);
    std::optional<PlanReply> reply = wait_for(request.header.plan_id, timeout);
    if (!reply)
      throw std::runtime_error("no reply on " + std::string(kReplyChannel) + " within " +
                               std::to_string(static_cast<int>(timeout)) + " s from a service of farm '" + farm_id_ +
                               "' on " + bus_->url() +
                               " (is sda serve running there, with the same --farm-id and key?)");
    const bool unknown = reply->status == PlanReply::Status::error && reply->error.rfind(kUnknownScene, 0) == 0;
    if (unknown && sent && attempt == 0) {  // the service let it go, or restarted: send it again
      sent_.erase(std::remove(sent_.begin(), sent_.end(), scene.hash), sent_.end());
      continue;
    }
    if (!sent && reply->status != PlanReply::Status::error) sent_.push_back(scene.hash);
    return *reply;
  }
}

std::unique_ptr<Policy> service_policy(ServiceClient& client, const Scene& scene, SceneBundle bundle, ServiceAsk ask,
                                       PolicyKind kind) {
  return std::make_unique<ServicePolicy>(client, scene, std::move(bundle), std::move(ask), kind);
}

std::string reply_json(const PlanReply& r) {
  using json = nlohmann::ordered_json;
  json choices = json::array(), order = json::array(), left = json::array();
  for (const auto& c : r.choices)
    choices.push_back({{"object", c.object},
                       {"predicted", number(c.predicted)},
                       {"simulated", !std::isnan(c.predicted)},
                       {"grasp", c.grasp.empty() ? json(nullptr) : json(c.grasp)}});
  for (const auto& s : r.order) order.push_back({{"object", s.object}, {"cost", number(s.cost)}});
  for (const auto& l : r.left) left.push_back({{"object", l.object}, {"status", l.status}, {"message", l.message}});
  json j = {{"reply", {{"format", "sdafarm-service-reply"}, {"version", kServiceReplyVersion}}},
            {"request_id", r.header.plan_id},
            {"client_id", r.client_id},
            {"farm_id", r.header.farm_id},
            {"status", std::string(to_string(r.status))},
            {"error", r.error.empty() ? json(nullptr) : json(r.error)},
            {"scene_hash", r.scene_hash},
            {"engine", r.engine},
            {"policy", r.policy},
            {"next_removal", r.choices.empty() || r.status != PlanReply::Status::planned ? json(nullptr) : choices[0]},
            {"choices", choices},
            {"order", order},
            {"plan_status", r.plan_status ? json(std::string(to_string(*r.plan_status))) : json(nullptr)},
            {"lower_bound", number(r.lower_bound)},
            {"gap", number(r.gap)},
            {"left", left},
            {"simulations", r.simulations},
            {"reused", r.reused},
            {"planning_time_s", r.planning_time}};
  return j.dump(2);
}

}  // namespace sda::cli
