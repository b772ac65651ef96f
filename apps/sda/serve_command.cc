// sda serve: planning as a service on the LCM bus. A robot's task layer sends a scene once and
// then its perceptions (plan_request_t on SDA_REQUEST); each is answered on SDA_REPLY with the
// next removal, its grasp and the whole order (plan_reply_t), the search's progress streamed on
// SDA_PROGRESS meanwhile (docs/service.md).
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/cli/command.h"
#include "apps/cli/farm_key_flag.h"
#include "apps/cli/lcm_url.h"
#include "apps/cli/loopback.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/plan_service.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"
#include "common/farm/control_plane.h"
#include "common/farm/lcm_bus.h"
#include "common/farm/scene_bundle.h"
#include "common/farm/wire.h"
#include "common/farm/zmq_context.h"
#include "common/util/periodic_thread.h"
#include "coordinator/farm/farm_coordinator.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

struct ServeFlags {
  std::string url, farm_id = "sda", scene_dir;
  std::string bind, advertise;  // --bind: plan on sda-worker processes, through this work endpoint
  std::optional<std::string> key_file;
  int workers = 1;
  int requests = 0;  // answer this many, then exit; 0: until SIGINT or SIGTERM
  int max_served = 8;
  PlannerFlags planner;
};

// A folder of our own for the scenes sent, removed at exit, unless --scene-dir names one.
class SceneFolder {
 public:
  explicit SceneFolder(const std::string& given) {
    if (!given.empty()) {
      path_ = given;
      return;
    }
    std::string pattern = (std::filesystem::temp_directory_path() / "sda-serve-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("could not make a folder for the scenes sent");
    path_ = pattern;
    owned_ = true;
  }
  ~SceneFolder() {
    std::error_code ignored;
    if (owned_) std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool owned_ = false;
};

// A farm's work plane for one served scene: the coordinator of that scene (bound to --bind,
// advertised in its heartbeats, sent for as long as the scene is served, so that its workers
// stay between requests), whose workers simulate the service's jobs. It owns what the
// coordinator borrows.
class FarmWorkPlane final : public JobDispatcher {
 public:
  FarmWorkPlane(ZmqContext& context, LcmBus& bus, const PlanRun& run, const PlannerSettings& settings,
                FarmCoordinatorSettings farm)
      : bundle_(bundle_scene(run.file, run.scene)),
        settings_(settings),
        coordinator_(context, bus, run.scene, bundle_, settings_, std::move(farm)),
        beat_(coordinator_.heartbeat_interval(), [this](std::int64_t seq) { coordinator_.heartbeat(seq, 0); }) {}
  void submit(const Job& job) override { coordinator_.work_plane().submit(job); }
  std::optional<Outcome> wait_any_for(double seconds) override {
    return coordinator_.work_plane().wait_any_for(seconds);
  }
  int cancel_queued() override { return coordinator_.work_plane().cancel_queued(); }
  int abandon() override { return coordinator_.work_plane().abandon(); }
  int capacity() const override { return coordinator_.work_plane().capacity(); }
  const std::string& endpoint() const { return coordinator_.advertised_endpoint(); }

 private:
  SceneBundle bundle_;
  PlannerSettings settings_;
  mutable FarmCoordinator coordinator_;
  PeriodicThread beat_;  // last: beats once the coordinator exists, stops before it goes
};

void log_reply(const PlanRequest* request, const PlanReply& reply) {
  std::fprintf(stderr, "sda serve: %s from %s: %s", reply.header.plan_id.c_str(), reply.client_id.c_str(),
               std::string(to_string(reply.status)).c_str());
  if (reply.status == PlanReply::Status::error)
    std::fprintf(stderr, ": %s\n", reply.error.c_str());
  else
    std::fprintf(stderr, ", next %s, %zu objects, %lld simulations, %lld reused, %.2f s%s\n",
                 reply.choices.empty() ? "-" : reply.choices.front().object.c_str(), reply.choices.size(),
                 static_cast<long long>(reply.simulations), static_cast<long long>(reply.reused), reply.planning_time,
                 request && request->scene ? " (scene sent with it)" : "");
}

// Without a key, a warning where others can reach the bus or the work endpoint.
void warn_without_key(const ServeFlags& f, const LcmBus& bus) {
  if (!lcm_heard_only_here(bus.url()) || (!f.bind.empty() && !is_loopback(f.bind)))
    std::cerr << "sda serve: warning: no farm key. Anyone on " << bus.url()
              << (f.bind.empty() ? "" : " or who reaches " + f.bind)
              << " can send requests, read the scenes and plans, or return invented costs (docs/security.md)\n";
}

// With --bind: each served scene's jobs go to the farm's workers through its own coordinator.
void plan_on_the_farm(const ServeFlags& f, ZmqContext& context, LcmBus& bus, const std::optional<FarmKey>& key,
                      ServiceOptions& options) {
  options.max_served = 1;  // one scene's coordinator at a time holds the work endpoint
  options.dispatcher = [&f, &context, &bus, &key](const PlanRun& run,
                                                  PlannerSettings& settings) -> std::unique_ptr<JobDispatcher> {
    if (run.engine_choice() == EngineChoice::both) throw UsageError("engine: a farm plans with one engine");
    FarmCoordinatorSettings farm;
    farm.bind = f.bind;
    farm.advertise = f.advertise;
    farm.work.farm_id = f.farm_id;
    farm.work.plan_id = "serve-" + run.scene.name;
    farm.work.engine = settings.engine;
    farm.work.key = key;
    auto plane = std::make_unique<FarmWorkPlane>(context, bus, run, settings, farm);
    std::cerr << "sda serve: " << run.scene.name << "'s jobs go to the farm's workers at " << plane->endpoint() << "\n";
    return plane;
  };
}

// The service on the bus: each request of this farm answered in turn, its progress streamed.
class Server {
 public:
  Server(const ServeFlags& f, LcmBus& bus, PlanService& service) : f_(f), bus_(bus), service_(service) {
    on_request(bus_, [this](const ArrivedRequest& arrived) { answer(arrived); });
  }
  std::int64_t answered() const { return answered_; }
  std::int64_t ignored() const { return ignored_; }

 private:
  void answer(const ArrivedRequest& arrived) {
    if (arrived.header.farm_id != f_.farm_id) {
      ++ignored_;
      return;
    }
    PlanReply reply;
    if (arrived.request) {
      const PlanRequest& request = *arrived.request;
      reply = service_.answer(request, [&](const PlanProgress& p) { publish_progress(request, p); });
    } else {
      reply.header = arrived.header;
      reply.client_id = arrived.client_id;
      reply.status = PlanReply::Status::error;
      reply.error = arrived.error;
    }
    reply.header.farm_id = f_.farm_id;
    reply.header.seq = seq_++;
    reply.header.utime = now_utime();
    publish(bus_, reply);
    log_reply(arrived.request ? &*arrived.request : nullptr, reply);
    ++answered_;
  }
  void publish_progress(const PlanRequest& request, const PlanProgress& p) {
    Progress m;
    m.header = {f_.farm_id, request.header.plan_id, seq_++, now_utime()};
    m.full_tree = p.full_tree;
    m.simulated = p.simulated;
    m.pruned = p.pruned;
    m.in_flight = p.in_flight;
    m.workers = f_.workers;
    if (std::isfinite(p.best_cost)) m.best_cost = p.best_cost;
    m.lower_bound = p.lower_bound;
    m.elapsed = p.elapsed;
    m.scene_name = request.scene ? request.scene->name : request.scene_hash;
    publish(bus_, m);
  }

  const ServeFlags& f_;
  LcmBus& bus_;
  PlanService& service_;
  std::int64_t seq_ = 0, answered_ = 0, ignored_ = 0;
};

int serve(const ServeFlags& f, const CommandLine& line) {
  check_workers(f.workers);
  if (f.requests < 0) throw UsageError("--requests must be ≥ 0 (0: until stopped)");
  if (f.max_served < 1 || f.max_served > 1000) throw UsageError("--max-served must be in 1..1000");
  if (f.planner.independent_piles) throw UsageError("--piles runs in sda plan and sda-coordinator only");
  virtual_farm_settings(f.planner, f.workers);  // refuses bad values before anything listens
  const SceneFolder scenes(f.scene_dir);
  const std::atomic<bool>& stop = stop_on_signals();
  ServiceOptions options;
  options.workers = f.workers;
  options.planner = f.planner;
  options.planner_vm = line.vm;
  options.scene_dir = scenes.path();
  options.max_served = static_cast<std::size_t>(f.max_served);
  options.interrupt = &stop;
  LcmBus bus(lcm_url(f.url));
  const std::optional<FarmKey> key = farm_key_from(f.key_file);
  if (key)
    bus.authenticate_with(*key);
  else
    warn_without_key(f, bus);
  ZmqContext context;
  if (!f.bind.empty()) plan_on_the_farm(f, context, bus, key, options);
  PlanService service(options);
  Server server(f, bus, service);
  std::cerr << "sda serve: farm " << f.farm_id << ", requests on " << kRequestChannel << ", replies on "
            << kReplyChannel << ", " << bus.url() << ", " << f.workers << " simulator thread"
            << (f.workers == 1 ? "" : "s") << (key ? ", farm key" : "") << "\n";
  while (!stop && (f.requests == 0 || server.answered() < f.requests)) bus.handle(100);
  std::cout << "sda serve: answered " << server.answered() << " requests; ignored " << server.ignored()
            << " of other farms, " << bus.malformed() << " malformed";
  if (key) std::cout << ", " << bus.unauthenticated() << " without the farm key's tag";
  if (bus.overflowed()) std::cout << ", " << bus.overflowed() << " dropped with the inbox full";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

int serve_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<ServeFlags>();
  Command command{"sda serve", "sda serve [--lcm-url URL] [--workers N]",
                  "plan on request: answer plan requests on the LCM bus (docs/service.md)"};
  command.notes =
      "\nThe planner flags are every request's, but for the policy, time limit, gap and engine a\n"
      "request names. SIGINT or SIGTERM stops it after the request under way (its search stops at\n"
      "once and is answered as interrupted). exit codes: 0 stopped, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("lcm-url", po::value(&f->url), "the bus (default: $LCM_DEFAULT_URL, else udpm multicast)")(
        "farm-id", po::value(&f->farm_id)->default_value(f->farm_id), "answer this farm's requests; ignore others")(
        "farm-key", farm_key_value(f->key_file),
        "seal replies and accept only sealed requests with this key (sda farm keygen; default: $SDA_FARM_KEY)")(
        "scene-dir", po::value(&f->scene_dir),
        "unpack the scenes sent here (default: a temporary folder, removed at exit)")(
        "max-served", po::value(&f->max_served)->default_value(f->max_served),
        "(scene, engine, policy, limits) kept warm between requests; the least recently asked goes")(
        "requests", po::value(&f->requests)->default_value(f->requests),
        "answer this many requests, then exit (0: until stopped)");
    o.add_options()("bind", po::value(&f->bind),
                    "plan on sda-worker processes: the work endpoint to bind (ZeroMQ), as sda-coordinator's")(
        "advertise", po::value(&f->advertise),
        "with --bind: the endpoint workers are told (default: --bind's, with this host's address)");
    add_workers_flag(o, f->workers, "simulator threads per request without --bind (default: the cores)");
    add_planner_flags(o, f->planner, false);
  };
  command.run = [f](const CommandLine& line) { return serve(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
