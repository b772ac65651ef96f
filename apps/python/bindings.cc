// _sdafarm: the C++ half of the `sdafarm` Python package (apps/python/sdafarm/__init__.py).
// Each function takes a scene file and the command line's own flags, so that Python and the
// shell validate and mean the same (docs/python.md); results come back as the JSON the
// commands write (docs/schemas/), which the Python half turns into objects.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <boost/program_options.hpp>
#include <filesystem>
#include <optional>
#include <sstream>
#include <tuple>

#include "apps/cli/engine_flag.h"
#include "apps/cli/generated_pile_file.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/policy_plan.h"
#include "apps/cli/removal_prediction.h"
#include "apps/cli/service_client.h"
#include "apps/cli/usage_error.h"
#include "common/farm/farm_key.h"
#include "common/farm/scene_bundle.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_summary.h"
#include "coordinator/report/report_json.h"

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
    plan = cli::plan_with_policy(run, choice.kind, settled, workers).plan;
    context.policy = std::string(to_string(choice.kind));
  }
  return {plan_report_json(run.scene, run.settings, plan, context), cli::plan_exit_code(plan)};
}

// `sda predict --json`'s document for removing `active`; with samples > 1 also from noisy
// copies (`sda predict --samples --pose-noise "POS,ROT" --seed`).
std::string predict(const std::string& scene_file, const std::string& active, const std::string& engine, int samples,
                    const std::string& pose_noise, std::uint64_t seed) {
  const Scene scene = load_scene(scene_file);
  cli::PredictionRequest request;
  request.active = active;
  request.engine = engine;
  request.sampling = cli::sampling_flags(samples, pose_noise, seed);
  const py::gil_scoped_release unlocked;
  return cli::prediction_json(scene, request, cli::predict_removal(scene, request));
}

// `sda scene generate`'s pile, written to `output` only when it loads: (its name, the deepest
// overlap its drops left).
std::pair<std::string, std::string> generate(const std::string& output, const std::string& kind, int objects,
                                             std::uint64_t seed, const std::string& engine) {
  const PileRequest request = cli::pile_request(kind, objects, "", seed, engine);
  const py::gil_scoped_release unlocked;
  const cli::WrittenPile written = cli::write_generated_pile(request, output, {}, {});
  return {written.pile.scene.name, written.deepest};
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
    const SceneBundle& bundle = bundle_of(scene_file);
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
  // A robot asks many times a minute about one scene: its file and meshes are loaded again
  // only when one of them was written since (or cannot be read: then the loader says why).
  const SceneBundle& bundle_of(const std::string& scene_file) {
    if (!bundle_ || bundle_file_ != scene_file || written_ != write_times(scene_file, *bundle_)) {
      bundle_ = bundle_scene(scene_file, load_scene(scene_file));
      bundle_file_ = scene_file;
      written_ = write_times(scene_file, *bundle_);
    }
    return *bundle_;
  }
  static std::vector<std::filesystem::file_time_type> write_times(const std::string& scene_file,
                                                                  const SceneBundle& bundle) {
    const auto written = [](const std::filesystem::path& p) {
      std::error_code error;
      const auto t = std::filesystem::last_write_time(p, error);
      return error ? std::filesystem::file_time_type::min() : t;
    };
    std::vector<std::filesystem::file_time_type> times{written(scene_file)};
    for (const auto& [path, bytes] : bundle.files)
      times.push_back(written(std::filesystem::path(scene_file).parent_path() / path));
    return times;
  }

  cli::ServiceClient client_;
  std::optional<SceneBundle> bundle_;
  std::string bundle_file_;
  std::vector<std::filesystem::file_time_type> written_;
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
  m.def("predict", &sda::predict, py::arg("scene_file"), py::arg("active"), py::arg("engine"), py::arg("samples"),
        py::arg("pose_noise"), py::arg("seed"));
  m.def("generate", &sda::generate, py::arg("output"), py::arg("kind"), py::arg("objects"), py::arg("seed"),
        py::arg("engine"));
}
