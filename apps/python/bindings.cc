// _sdafarm: the C++ half of the `sdafarm` Python package (apps/python/sdafarm/__init__.py).
// Each function takes a scene file and the command line's own flags, so that Python and the
// shell validate and mean the same (docs/python.md); results come back as the JSON the
// commands write (docs/schemas/), which the Python half turns into objects.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <boost/program_options.hpp>
#include <array>
#include <chrono>
#include <optional>
#include <sstream>
#include <tuple>

#include "apps/cli/engine_flag.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/service_client.h"
#include "apps/cli/usage_error.h"
#include "common/farm/farm_key.h"
#include "common/farm/scene_bundle.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_summary.h"
#include "common/scene/scene_writer.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/policy/rollout.h"
#include "coordinator/report/report_json.h"
#include "worker/engines/simulator_stack.h"
#include "worker/generator/pile_generator.h"

namespace py = pybind11;
namespace po = boost::program_options;

namespace sda {
namespace {

// (report JSON, exit code as `sda plan`'s). `policy` as `sda plan --policy`.
std::pair<std::string, int> plan(const std::string& scene_file, const std::string& policy, int workers,
                                 const std::vector<std::string>& flags) {
  if (workers < 1 || workers > 1024) throw cli::UsageError("workers must be in 1..1024");
  cli::PlannerFlags planner;
  const po::variables_map vm = cli::parse_planner_flags(flags, planner);
  const py::gil_scoped_release unlocked;  // a plan takes seconds to hours: let Python threads run
  cli::PlanRun run(scene_file, vm, planner);
  const Outcome settled = run.settle_root();
  const cli::PolicyChoice choice = cli::policy_from_flag(policy);
  const std::string command = "sdafarm.plan";
  Plan plan;
  ReportContext context = run.report_context(command, workers, settled);
  if (choice.kind == PolicyKind::sda) {
    run.settings = with_policy_depth(run.settings, choice);
    std::string note;
    plan = cli::plan_root(run, settled.child, workers, nullptr, note);
  } else {
    ThreadPoolDispatcher dispatcher(run.stack, workers);
    const auto chosen = make_policy(choice.kind, {&run.scene, &dispatcher, run.settings, run.settings.sampling.seed, true});
    const auto start = std::chrono::steady_clock::now();
    const Rollout rollout = roll_out(*chosen, settled.child, dispatcher, run.settings);
    plan.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    plan.statistics.simulations_run = rollout.simulations;
    plan.statistics.full_tree = full_tree_size(static_cast<int>(settled.child.objects.size()));
    if (rollout.complete) plan.ranked.push_back(rollout.sequence);
    context.policy = std::string(to_string(choice.kind));
  }
  return {plan_report_json(run.scene, run.settings, plan, context), cli::plan_exit_code(plan)};
}

// `sda predict --json`'s document for removing `active`.
std::string predict(const std::string& scene_file, const std::string& active, const std::string& engine) {
  const Scene scene = load_scene(scene_file);
  const int index = scene.object_index(active);
  if (index < 0) throw cli::UsageError("the scene has no object '" + active + "'");
  const py::gil_scoped_release unlocked;
  const EngineKind kind = cli::engine_from_flag(cli::engine_or_scenes(engine, scene.settled_with));
  const SimulatorStack simulator(scene, engine_choice_of(kind));
  const Outcome settled = cli::settle_perceived(simulator, scene, to_string(kind));
  Job job;
  job.configuration = settled.child;
  job.active = index;
  job.cost = scene.planner.cost;
  job.weights = scene.planner.weights;
  job.engine = kind;
  const Outcome out = simulator.simulate(job);
  const bool accepted = out.status == OutcomeStatus::ok && out.cost(job.cost) <= scene.planner.threshold;
  return judged_removal_json({scene.name, active, out, job.cost, scene.planner.threshold, accepted,
                              settled.stats.wall_time})
      .dump();
}

// `sda scene generate`'s pile, written to `output`; its summary line.
std::string generate(const std::string& output, const std::string& kind, int objects, std::uint64_t seed,
                     const std::string& engine) {
  PileRequest request;
  if (kind == "container")
    request.kind = PileKind::container;
  else if (kind == "shelf")
    request.kind = PileKind::shelf;
  else
    throw cli::UsageError("kind must be container or shelf, not '" + kind + "'");
  if (objects < 1 || objects > 40) throw cli::UsageError("objects must be in 1..40");
  request.objects = objects;
  request.seed = seed;
  request.engine = cli::engine_from_flag(engine);
  const py::gil_scoped_release unlocked;
  GeneratedPile pile = generate_pile(request);
  write_text_file(output, scene_yaml(pile.scene));
  return pile.scene.name;
}

// A client of a running `sda serve` (apps/cli/service_client.h): each ask() a reply as JSON.
class ServiceConnection {
 public:
  ServiceConnection(const std::string& lcm_url, const std::string& farm_id, const std::string& farm_key)
      : client_(lcm_url, farm_key.empty() ? std::nullopt : std::optional<FarmKey>(read_farm_key_file(farm_key)),
                farm_id) {}
  // `perceived`: (name, position, quaternion w x y z) of each object there; empty: the file's poses.
  std::string ask(const std::string& scene_file,
                  const std::vector<std::tuple<std::string, std::array<double, 3>, std::array<double, 4>>>& perceived,
                  bool settle, const std::string& policy, double time_limit, double gap, const std::string& engine,
                  double timeout) {
    if (!(timeout > 0)) throw cli::UsageError("timeout must be > 0 seconds");
    if (!(time_limit >= 0)) throw cli::UsageError("time_limit must be ≥ 0 seconds");
    const Scene scene = load_scene(scene_file);
    const SceneBundle bundle = bundle_scene(scene_file, scene);
    PlanRequest request;
    for (const auto& [name, p, q] : perceived) {
      Pose pose;
      pose.position = {p[0], p[1], p[2]};
      pose.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      request.perceived.emplace_back(name, pose);
    }
    request.settle = settle;
    request.policy = policy;
    request.time_limit = time_limit;
    request.gap = gap;
    request.engine = engine;
    const py::gil_scoped_release unlocked;
    return cli::reply_json(client_.ask(request, bundle, time_limit + timeout));
  }

 private:
  cli::ServiceClient client_;
};

}  // namespace
}  // namespace sda

PYBIND11_MODULE(_sdafarm, m) {
  m.doc() = "sdafarm's C++ half: see the sdafarm package";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sda::SceneError& e) {
      py::list problems;
      for (const auto& q : e.problems()) problems.append(py::make_tuple(q.file, q.line, q.key, q.message));
      py::module_::import("sdafarm").attr("_raise_scene_error")(e.what(), problems);
    } catch (const sda::cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::runtime_error& e) {  // no reply in time, a bus that cannot be opened
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  m.def(
      "check_scene",
      [](const std::string& file) {
        std::ostringstream summary;
        sda::print_scene_summary(sda::load_scene(file), summary);
        return summary.str();
      },
      py::arg("file"));
  py::class_<sda::ServiceConnection>(m, "ServiceConnection")
      .def(py::init<const std::string&, const std::string&, const std::string&>(), py::arg("lcm_url"),
           py::arg("farm_id"), py::arg("farm_key"))
      .def("ask", &sda::ServiceConnection::ask, py::arg("scene_file"), py::arg("perceived"), py::arg("settle"),
           py::arg("policy"), py::arg("time_limit"), py::arg("gap"), py::arg("engine"), py::arg("timeout"));
  m.def("plan", &sda::plan, py::arg("scene_file"), py::arg("policy"), py::arg("workers"), py::arg("flags"));
  m.def("predict", &sda::predict, py::arg("scene_file"), py::arg("active"), py::arg("engine"));
  m.def("generate", &sda::generate, py::arg("output"), py::arg("kind"), py::arg("objects"), py::arg("seed"),
        py::arg("engine"));
}
