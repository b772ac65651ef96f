// sda request SCENE: ask a running `sda serve` what to remove next, and print its reply.
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/service_client.h"
#include "apps/sda/commands.h"
#include "common/farm/scene_bundle.h"
#include "common/scene/scene_loader.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

struct RequestFlags {
  std::string url, farm_id = "sda", perceived, policy = "sda", engine;
  std::optional<std::string> key_file;
  double time_limit = 0, gap = -1, timeout = 60;
  int repeat = 1;
  bool no_settle = false, json = false;
};

void print_reply(const PlanReply& r, std::ostream& out) {
  out << std::fixed << std::setprecision(4);
  out << "request " << r.header.plan_id << ": " << to_string(r.status);
  if (r.status == PlanReply::Status::error) {
    out << ": " << r.error << "\n";
    return;
  }
  out << " (" << r.policy << ", " << r.engine;
  if (r.plan_status) out << ", " << to_string(*r.plan_status);
  out << ")\n";
  if (!r.choices.empty()) {
    const auto& next = r.choices.front();
    out << "next removal: " << next.object;
    if (!next.grasp.empty()) out << ", grasp " << next.grasp;
    if (!std::isnan(next.predicted)) out << ", predicted cost " << next.predicted;
    out << "\n";
  }
  out << "order:";
  for (const auto& s : r.order) {
    out << " " << s.object;
    if (!std::isnan(s.cost)) out << " (" << s.cost << ")";
  }
  out << "\n";
  if (r.plan_status) out << "lower bound " << r.lower_bound << ", gap " << r.gap << "\n";
  for (const auto& l : r.left) out << "left: " << l.object << " " << l.status << ": " << l.message << "\n";
  out << r.simulations << " simulations, " << r.reused << " outcomes reused, " << std::setprecision(2)
      << r.planning_time << " s planning\n";
}

int request(const RequestFlags& f, const CommandLine& line) {
  if (f.repeat < 1 || f.repeat > 1000) throw UsageError("--repeat must be in 1..1000");
  if (!(f.timeout > 0)) throw UsageError("--timeout must be > 0 seconds");
  if (!(f.time_limit >= 0)) throw UsageError("--time-limit must be ≥ 0 seconds");
  const std::string file = line.vm["scene"].as<std::string>();
  const Scene scene = load_scene(file);
  const SceneBundle bundle = bundle_scene(file, scene);
  PlanRequest ask;
  if (!f.perceived.empty())  // another file of the same objects: their poses are the perception
    for (const auto& object : load_scene(f.perceived).objects) ask.perceived.emplace_back(object.name, object.pose);
  ask.settle = !f.no_settle;
  ask.policy = f.policy;
  ask.time_limit = f.time_limit;
  ask.gap = f.gap;
  ask.engine = f.engine;
  ServiceClient client(lcm_url(f.url), farm_key_from(f.key_file), f.farm_id);
  int code = kExitOk;
  for (int i = 0; i < f.repeat; ++i) {
    const PlanReply reply = client.ask(ask, bundle, f.time_limit + f.timeout);
    if (f.json)
      std::cout << reply_json(reply) << "\n";
    else
      print_reply(reply, std::cout);
    code = reply.status == PlanReply::Status::planned ? kExitOk
           : reply.status == PlanReply::Status::error ? kExitError
                                                      : kExitNo;
  }
  return code;
}

}  // namespace

int request_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<RequestFlags>();
  Command command{"sda request", "sda request SCENE", "ask a running sda serve what to remove next", "scene"};
  command.notes =
      "\nThe scene's files go with the first request; later ones name it by its hash.\n"
      "exit codes: 0 planned, 1 nothing can be removed, 2 error (the reply's, or none in --timeout)\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("perceived", po::value(&f->perceived),
                    "a scene file of the same objects whose poses are the perception (default: SCENE's own)")(
        "no-settle", po::bool_switch(&f->no_settle), "the perceived poses are at rest: do not settle them")(
        "policy", po::value(&f->policy)->default_value(f->policy), "sda, sda-depthN, greedy, top-first, …")(
        "time-limit", po::value(&f->time_limit)->default_value(f->time_limit), "[s] of planning (0: the service's)")(
        "gap", po::value(&f->gap)->default_value(f->gap), "stop within this relative gap (< 0: the service's)")(
        "engine", po::value(&f->engine), "simbody or mujoco (default: the scene's, else the service's)")(
        "lcm-url", po::value(&f->url), "the bus (default: $LCM_DEFAULT_URL, else udpm multicast)")(
        "farm-id", po::value(&f->farm_id)->default_value(f->farm_id), "the service's farm")(
        "farm-key", farm_key_value(f->key_file), "seal the request with this key (default: $SDA_FARM_KEY)")(
        "timeout", po::value(&f->timeout)->default_value(f->timeout),
        "[s] to wait for the reply, beyond the time limit")("repeat", po::value(&f->repeat)->default_value(f->repeat),
                                                            "ask this many times (the cache warms)")(
        "json", po::bool_switch(&f->json), "print the reply as JSON (docs/schemas/service-reply.schema.json)");
  };
  command.run = [f](const CommandLine& line) { return request(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
