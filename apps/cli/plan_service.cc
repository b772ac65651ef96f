#include "apps/cli/plan_service.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "apps/cli/plan_run.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/simulator_farm.h"
#include "common/farm/scene_bundle.h"
#include "common/search/perceived_configuration.h"
#include "coordinator/policy/policy.h"

namespace sda::cli {

// One (scene, engine, policy, limits): its scene and simulators, and the policy, whose search
// keeps the outcomes of every earlier request. Declared in the order they borrow one another.
struct PlanService::Served {
  std::string key;
  std::unique_ptr<PlanRun> run;
  PlannerSettings settings;
  std::unique_ptr<JobDispatcher> dispatcher;
  std::function<void(const PlanProgress&)> progress;  // the request under way's
  std::unique_ptr<Policy> policy;
};

namespace {

std::string key_of(const PlanRequest& r) {
  return r.scene_hash + "|" + r.engine + "|" + (r.policy.empty() ? "sda" : r.policy) + "|" +
         std::to_string(r.time_limit) + "|" + std::to_string(r.gap);
}

// The perception as a configuration: each named object at its pose, ascending; the scene file's
// poses where nothing is named. Throws std::runtime_error naming an object the scene lacks.
Configuration perception(const Scene& scene, const PlanRequest& r) {
  if (r.perceived.empty()) return perceived_configuration(scene);
  std::vector<std::pair<int, Pose>> named;
  for (const auto& [name, pose] : r.perceived) {
    const int index = scene.object_index(name);
    if (index < 0) throw std::runtime_error("object_names: '" + name + "' is not an object of scene " + scene.name);
    named.emplace_back(index, pose);
  }
  std::sort(named.begin(), named.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Configuration c;
  for (const auto& [index, pose] : named) {
    c.objects.push_back(index);
    c.poses.push_back(pose);
  }
  return c;
}

PlanReply reply_to(const PlanRequest& r) {
  PlanReply reply;
  reply.header = r.header;
  reply.client_id = r.client_id;
  reply.scene_hash = r.scene_hash;
  reply.policy = r.policy.empty() ? "sda" : r.policy;
  return reply;
}

// The decision in the reply's terms: objects by name, what was not simulated NaN.
void fill_reply(const Decision& d, const Scene& scene, PlanReply& reply) {
  const auto name = [&](int object) { return scene.objects[static_cast<std::size_t>(object)].name; };
  bool any_finite = false;
  for (int object : d.preference) {
    PlanReply::Choice c;
    c.object = name(object);
    if (const auto p = d.predicted.find(object); p != d.predicted.end()) {
      c.predicted = p->second;
      any_finite = any_finite || std::isfinite(p->second);
    }
    if (const auto g = d.grasps.find(object); g != d.grasps.end()) c.grasp = g->second;
    reply.choices.push_back(c);
  }
  for (std::size_t i = 0; i < d.order.size(); ++i)
    reply.order.push_back({name(d.order[i]), i < d.order_predicted.size() ? d.order_predicted[i] : NAN});
  reply.plan_status = d.status;
  reply.lower_bound = d.lower_bound;
  reply.gap = d.gap;
  for (const auto& l : d.left) reply.left.push_back({name(l.object), std::string(to_string(l.status)), l.message});
  // A policy that simulates knows when no removal can be carried out; the rules of thumb do not.
  const bool simulates = !d.predicted.empty();
  reply.status = simulates && !any_finite ? PlanReply::Status::nothing_removable : PlanReply::Status::planned;
  reply.simulations = d.simulations;
  reply.reused = d.reused;
  reply.planning_time = d.planning_time;
}

}  // namespace

PlanService::PlanService(ServiceOptions options) : options_(std::move(options)) {
  std::filesystem::create_directories(options_.scene_dir);
}

PlanService::~PlanService() = default;

PlanReply PlanService::answer(const PlanRequest& request, const std::function<void(const PlanProgress&)>& progress) {
  try {
    return plan(request, progress);
  } catch (const std::exception& e) {  // a bad scene, flag or perception: the client is told
    PlanReply reply = reply_to(request);
    reply.status = PlanReply::Status::error;
    reply.error = e.what();
    return reply;
  }
}

const Scene& PlanService::scene_of(const PlanRequest& request) {
  if (const auto known = scenes_.find(request.scene_hash); known != scenes_.end()) {
    scene_order_.remove(request.scene_hash);
    scene_order_.push_back(request.scene_hash);
    return known->second;
  }
  if (!request.scene)
    throw std::runtime_error(std::string(kUnknownScene) + " " + request.scene_hash +
                             ": send it with scene_yaml (and its files) first");
  if (request.scene->hash != request.scene_hash)
    throw std::runtime_error("scene_hash " + request.scene_hash + " is not the hash of the scene sent with it");
  Scene scene = unpack_scene(*request.scene, options_.scene_dir);  // checks caps, hash, paths and the scene
  while (scenes_.size() >= options_.max_scenes && !scene_order_.empty()) {
    const std::string oldest = scene_order_.front();
    scene_order_.pop_front();
    std::error_code ignored;
    std::filesystem::remove_all(options_.scene_dir / oldest, ignored);
    scenes_.erase(oldest);
    served_.remove_if([&](const auto& s) { return s->key.rfind(oldest + "|", 0) == 0; });
  }
  scene_order_.push_back(request.scene_hash);
  return scenes_.insert_or_assign(request.scene_hash, std::move(scene)).first->second;
}

PlanService::Served& PlanService::served(const PlanRequest& request, const Scene& scene) {
  const std::string key = key_of(request);
  const auto found = std::find_if(served_.begin(), served_.end(), [&](const auto& s) { return s->key == key; });
  if (found != served_.end()) {
    served_.splice(served_.begin(), served_, found);
    return *served_.front();
  }
  if (!request.engine.empty() && !parse_engine_kind(request.engine))
    throw UsageError("engine must be simbody or mujoco, not '" + request.engine + "'");
  const double ceiling = options_.planner.time_limit;
  if (ceiling > 0 && request.time_limit > ceiling)
    throw UsageError("time_limit " + std::to_string(request.time_limit) + " s is over this service's own limit of " +
                     std::to_string(ceiling) + " s (its --time-limit)");
  PlannerFlags flags = options_.planner;
  if (request.time_limit > 0) flags.time_limit = request.time_limit;
  if (request.gap >= 0) flags.gap = request.gap;
  if (!request.engine.empty()) flags.engine = request.engine;
  const PolicyChoice choice = policy_from_flag(request.policy.empty() ? "sda" : request.policy);
  // Room first: a farm's context binds its work endpoint, which the one it replaces must free.
  while (!served_.empty() && served_.size() >= options_.max_served) served_.pop_back();
  auto s = std::make_unique<Served>();
  s->key = key;
  s->run = std::make_unique<PlanRun>(scene, options_.planner_vm, flags);
  if (s->run->engine_choice() == EngineChoice::both)
    throw UsageError("engine: a service plans with one engine, simbody or mujoco");
  s->settings = with_policy_depth(s->run->settings, choice);
  s->settings.interrupt = options_.interrupt;
  s->dispatcher = options_.dispatcher ? options_.dispatcher(*s->run, s->settings)
                                      : simulator_farm(s->run->stack, options_.workers, flags, s->settings);
  Served* self = s.get();
  s->policy = make_policy(choice.kind, {&s->run->scene, s->dispatcher.get(), s->settings, flags.seed, true});
  s->policy->on_progress([self](const PlanProgress& p) {
    if (self->progress) self->progress(p);
  });
  served_.push_front(std::move(s));
  return *served_.front();
}

PlanReply PlanService::plan(const PlanRequest& request, const std::function<void(const PlanProgress&)>& progress) {
  Served& s = served(request, scene_of(request));
  const Scene& scene = s.run->scene;
  PlanReply reply = reply_to(request);
  reply.engine = s.run->engine_name();
  Configuration perceived = perception(scene, request);
  if (request.settle) {
    const Outcome settled = s.run->stack.settle(perceived);
    if (settled.status != OutcomeStatus::ok)
      throw std::runtime_error("the perceived poses do not come to rest in " + reply.engine + ": " + settled.message +
                               (scene.settled_with.empty() || scene.settled_with == reply.engine
                                    ? std::string()
                                    : " (the scene was settled with " + scene.settled_with + ")"));
    perceived = settled.child;
  }
  if (perceived.objects.empty()) throw std::runtime_error("object_names: the perception holds no object to remove");
  s.progress = progress;
  struct Unhook {  // however decide() ends: the progress callback is this request's only
    std::function<void(const PlanProgress&)>& progress;
    ~Unhook() { progress = nullptr; }
  } unhook{s.progress};
  fill_reply(s.policy->decide(perceived, true), scene, reply);
  return reply;
}

}  // namespace sda::cli
