// sda predict SCENE --active NAME: simulate one removal and judge it (paper §V).
#include <boost/program_options.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/cli/plan_run.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/search/perceived_configuration.h"
#include "coordinator/report/report_json.h"
#include "worker/engines/engines.h"
#include "worker/simulation/local_simulator.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

void write_trajectory_csv(const Scene& scene, const Outcome& out, const std::string& file) {
  std::ofstream csv(file);
  if (!csv) throw std::runtime_error("cannot write trajectory file " + file);
  csv << "t,object,x,y,z,qw,qx,qy,qz\n";
  auto row = [&](double t, const std::string& name, const Pose& p) {
    char line[256];
    std::snprintf(line, sizeof line, "%.3f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t, name.c_str(), p.position.x(),
                  p.position.y(), p.position.z(), p.orientation.w(), p.orientation.x(), p.orientation.y(),
                  p.orientation.z());
    csv << line;
  };
  for (const auto& traj : out.trajectories)
    for (std::size_t i = 0; i < traj.poses.size(); ++i)
      row(i * out.record_interval, scene.objects[traj.object].name, traj.poses[i]);
  for (std::size_t i = 0; i < out.gripper_trajectory.size(); ++i)
    row(i * out.record_interval, "gripper", out.gripper_trajectory[i]);
}

std::string six_digits(double v) {  // for the text verdict
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int predict_command(const std::vector<std::string>& args) {
  po::options_description options("sda predict SCENE --active NAME — simulate one removal and judge it");
  std::string cost_name, trajectory, engine = "simbody";
  double threshold = 0;
  options.add_options()("help,h", "print this help")("active", po::value<std::string>(),
                                                     "the object to remove (required)")(
      "cost", po::value(&cost_name), "cost to judge by (default: the scene's planner.cost)")(
      "engine", po::value(&engine)->default_value(engine), kEngineHelp)(
      "threshold", po::value(&threshold), "accept at or below this cost (default: the scene's planner.threshold)")(
      "trajectory", po::value(&trajectory), "write every object's and the gripper's poses at 100 Hz to this CSV")(
      "local", "simulate with only the objects the removal can reach, certified (docs/simulation.md)")(
      "json", "print the result as JSON");
  po::variables_map vm;
  try {
    vm = parse_scene_arguments(args, options);
  } catch (const po::error& e) {
    std::cerr << "sda predict: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options << "\nexit codes: 0 accepted, 1 rejected, 2 error\n";
    return kExitOk;
  }
  if (!vm.count("scene") || !vm.count("active")) {
    std::cerr << "sda predict: expected `sda predict SCENE --active NAME`\n" << options;
    return kExitError;
  }
  return run_guarded("sda predict", [&] {
    const Scene scene = load_scene(vm["scene"].as<std::string>());
    const std::string active = vm["active"].as<std::string>();
    const int index = scene.object_index(active);
    if (index < 0) {
      std::cerr << "sda predict: the scene has no object '" << active << "'\n";
      return kExitError;
    }
    CostKind cost = scene.planner.cost;
    if (vm.count("cost")) {
      auto parsed = parse_cost_kind(cost_name);
      if (!parsed) {
        std::cerr << "sda predict: --cost: unknown cost '" << cost_name << "'\n";
        return kExitError;
      }
      cost = *parsed;
    }
    if (!vm.count("threshold")) threshold = scene.planner.threshold;

    const auto simulator = make_simulator(engine_from_flag(engine), scene);
    const Outcome settled = settle_perceived(*simulator, scene);
    Job job;
    job.configuration = settled.child;
    job.active = index;
    job.cost = cost;
    job.weights = scene.planner.weights;
    job.record_trajectories = !trajectory.empty();
    job.engine = simulator->engine();
    const LocalSimulator local(scene, *simulator, simulator->settings());
    const Outcome out = vm.count("local") ? local.simulate(job) : simulator->simulate(job);
    if (!trajectory.empty()) write_trajectory_csv(scene, out, trajectory);
    const double value = out.cost(cost);
    const bool accepted = out.status == OutcomeStatus::ok && value <= threshold;
    const auto& c = out.costs;
    if (vm.count("json")) {
      // Through the JSON library: a scene name or a message with a quote or a newline in it
      // stays valid JSON. Non-finite numbers are null.
      const auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; };
      const nlohmann::ordered_json result = {{"scene", scene.name},
                                             {"active", active},
                                             {"status", to_string(out.status)},
                                             {"grasp", out.grasp},
                                             {"message", out.message},
                                             {"cost", to_string(cost)},
                                             {"value", number(value)},
                                             {"threshold", number(threshold)},
                                             {"accepted", accepted},
                                             {"costs",
                                              {{"pose_shift", number(c.pose_shift)},
                                               {"path_length", number(c.path_length)},
                                               {"swept_volume", number(c.swept_volume)},
                                               {"weighted_swept_volume", number(c.weighted_swept_volume)}}},
                                             {"stats",
                                              {{"simulated_time", number(out.stats.simulated_time)},
                                               {"grasp_time", number(out.grasp_time)},
                                               {"release_time", number(out.release_time)},
                                               {"wall_time", number(out.stats.wall_time)},
                                               {"steps", out.stats.steps},
                                               {"peak_gripper_force", number(out.stats.peak_gripper_force)},
                                               {"settle_wall_time", number(settled.stats.wall_time)}}},
                                             {"attempts", attempts_json(out)}};
      std::cout << result.dump(1) << "\n";
    } else {
      std::printf("remove '%s' from %s: %s%s%s\n", active.c_str(), scene.name.c_str(),
                  std::string(to_string(out.status)).c_str(), out.message.empty() ? "" : " — ", out.message.c_str());
      if (!out.grasp.empty()) std::printf("  grasp             %s\n", out.grasp.c_str());
      for (const GraspAttempt& a : out.attempts)
        std::printf("  given up          %s: %s, %s (%.2f s wall)\n", a.grasp.c_str(),
                    std::string(to_string(a.status)).c_str(), a.message.c_str(), a.wall_time);
      std::printf(
          "  pose_shift        %.4f m\n  path_length       %.4f m\n  swept_volume      %.4f\n"
          "  weighted_swept    %.4f\n",
          c.pose_shift, c.path_length, c.swept_volume, c.weighted_swept_volume);
      std::printf("  verdict           %s (%s %s threshold %g)\n", accepted ? "accepted" : "rejected",
                  std::string(to_string(cost)).c_str(),
                  std::isfinite(value) ? six_digits(value).c_str() : "infinite, the step failed,", threshold);
      std::printf("  simulated         %.2f s in %.2f s wall (%.1fx real time), %lld steps; settling %.2f s wall\n",
                  out.stats.simulated_time, out.stats.wall_time, out.stats.simulated_time / out.stats.wall_time,
                  static_cast<long long>(out.stats.steps), settled.stats.wall_time);
      if (out.release_time > 0)  // the gripper's timeline: what of the simulated time is its path, what settling
        std::printf("  timeline          grasped at %.2f s, released at %.2f s, at rest %.2f s later\n", out.grasp_time,
                    out.release_time, out.stats.simulated_time - out.release_time);
      std::printf("  gripper force     %.1f N at most\n", out.stats.peak_gripper_force);
      if (vm.count("local"))
        std::printf("  locality          %d of %zu objects simulated, %d run%s\n", out.stats.objects_simulated,
                    job.configuration.objects.size(), out.stats.local_runs, out.stats.local_runs == 1 ? "" : "s");
    }
    return accepted ? kExitOk : kExitNo;
  });
}

}  // namespace sda::cli
