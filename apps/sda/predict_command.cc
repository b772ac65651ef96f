// sda predict SCENE --active NAME: simulate one removal and judge it (paper §V).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/engine_flag.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/removal_prediction.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "coordinator/report/report_json.h"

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

struct PredictFlags {
  std::string active, cost_name, trajectory, engine;  // engine: empty for the scene's
  double threshold = 0;
  bool threshold_given = false, local = false, json = false;
  std::vector<std::string> set;  // --set NAME=VALUE
  int samples = 1;               // with --pose-noise: the removal from noisy copies too
  std::string pose_noise = "0,0";
  std::uint64_t seed = 0;
  std::string drops = "finite";
};

// The removal the flags name.
PredictionRequest request_of(const PredictFlags& f) {
  PredictionRequest request;
  request.active = f.active;
  request.cost_name = f.cost_name;
  if (f.threshold_given) request.threshold = f.threshold;
  request.engine = f.engine;
  request.local = f.local;
  request.record_trajectories = !f.trajectory.empty();
  request.set = f.set;
  request.sampling = sampling_flags(f.samples, f.pose_noise, f.seed);
  const auto drops = parse_drop_policy(f.drops);
  if (!drops) throw UsageError("--drops must be finite or infinite, not '" + f.drops + "'");
  request.drops = *drops;
  return request;
}

void print_prediction(const Scene& scene, const PredictFlags& f, const Prediction& p) {
  const Outcome& out = p.out;
  const double value = out.cost(p.cost);
  const auto& c = out.costs;
  std::printf("remove '%s' from %s: %s%s%s\n", f.active.c_str(), scene.name.c_str(),
              std::string(to_string(out.status)).c_str(), out.message.empty() ? "" : " — ", out.message.c_str());
  if (!out.grasp.empty()) std::printf("  grasp             %s\n", out.grasp.c_str());
  for (const GraspAttempt& a : out.attempts)
    std::printf("  given up          %s: %s, %s (%.2f s wall)\n", a.grasp.c_str(),
                std::string(to_string(a.status)).c_str(), a.message.c_str(), a.wall_time);
  std::printf(
      "  pose_shift        %.4f m\n  path_length       %.4f m\n  swept_volume      %.4f\n"
      "  weighted_swept    %.4f\n",
      c.pose_shift, c.path_length, c.swept_volume, c.weighted_swept_volume);
  // With finite drops a fallen object leaves the pile: its fall is the step's cost, not its shift.
  for (const Drop& d : out.dropped)
    std::printf("  dropped           '%s', a fall of %.2f m out of the workspace: costs %s\n",
                scene.objects[static_cast<std::size_t>(d.object)].name.c_str(), d.fall_height,
                six_digits(d.cost).c_str());
  std::printf("  verdict           %s (%s %s threshold %g)\n", p.accepted ? "accepted" : "rejected",
              std::string(to_string(p.cost)).c_str(),
              std::isfinite(value) ? six_digits(value).c_str() : "infinite, the step failed,", p.threshold);
  std::printf("  simulated         %.2f s in %.2f s wall (%.1fx real time), %lld steps; settling %.2f s wall\n",
              out.stats.simulated_time, out.stats.wall_time, out.stats.simulated_time / out.stats.wall_time,
              static_cast<long long>(out.stats.steps), p.settled.stats.wall_time);
  // The gripper's timeline: what of the simulated time is its path, what settling. A run stopped
  // on the way (a blocked gripper, a budget) ends before its planned release.
  if (out.release_time > 0 && out.stats.simulated_time >= out.release_time)
    std::printf("  timeline          grasped at %.2f s, released at %.2f s, at rest %.2f s later\n", out.grasp_time,
                out.release_time, out.stats.simulated_time - out.release_time);
  else if (out.release_time > 0 && out.stats.simulated_time >= out.grasp_time)
    std::printf("  timeline          grasped at %.2f s, stopped at %.2f s, before the release planned at %.2f s\n",
                out.grasp_time, out.stats.simulated_time, out.release_time);
  else if (out.release_time > 0)
    std::printf("  timeline          stopped at %.2f s, before the grasp planned at %.2f s\n", out.stats.simulated_time,
                out.grasp_time);
  std::printf("  gripper force     %.1f N at most\n", out.stats.peak_gripper_force);
  if (f.local)
    std::printf("  locality          %d of %zu objects simulated, %d run%s\n", out.stats.objects_simulated,
                p.settled.child.objects.size(), out.stats.local_runs, out.stats.local_runs == 1 ? "" : "s");
}

// Each noisy copy's outcome, then the spread over them and the perception itself.
void print_samples(const SamplingSettings& sampling, const Prediction& p) {
  std::printf(
      "  noisy copies      %zu of %d came to rest (pose noise %g mm, %g°, seed %llu), each then removed from:\n",
      p.samples.size(), sampling.samples - 1, sampling.noise.position * 1000, sampling.noise.rotation * 180 / M_PI,
      static_cast<unsigned long long>(sampling.seed));
  for (const PredictionSample& s : p.left_out)
    std::printf("    copy %-4d did not come to rest: %s%s%s\n", s.index, std::string(to_string(s.out.status)).c_str(),
                s.out.message.empty() ? "" : ", ", s.out.message.c_str());
  std::vector<double> costs{p.out.cost(p.cost)};
  int ok = p.out.status == OutcomeStatus::ok ? 1 : 0, with_event = p.events > 0 ? 1 : 0;
  for (const PredictionSample& s : p.samples) {
    const double value = s.out.cost(p.cost);
    std::printf("    copy %-4d %-17s %-10s %d event%s%s%s\n", s.index, std::string(to_string(s.out.status)).c_str(),
                six_digits(value).c_str(), s.events, s.events == 1 ? "" : "s", s.out.grasp.empty() ? "" : ", ",
                s.out.grasp.c_str());
    costs.push_back(value);
    ok += s.out.status == OutcomeStatus::ok ? 1 : 0;
    with_event += s.events > 0 ? 1 : 0;
  }
  std::sort(costs.begin(), costs.end());  // infinite (failed) last
  const std::size_t n = costs.size();
  std::printf("  spread            ok in %d of %zu; %s min %s, median %s, max %s; an event in %d of %zu\n", ok, n,
              std::string(to_string(p.cost)).c_str(), six_digits(costs.front()).c_str(),
              six_digits(costs[(n - 1) / 2]).c_str(), six_digits(costs.back()).c_str(), with_event, n);
}

int run_predict(const std::string& file, const PredictFlags& f) {
  const Scene scene = load_scene(file);
  const PredictionRequest request = request_of(f);
  const Prediction p = predict_removal(scene, request);
  if (!f.trajectory.empty()) write_trajectory_csv(scene, p.out, f.trajectory);
  if (f.json) {
    std::cout << prediction_json(scene, request, p) << "\n";
  } else {
    print_prediction(scene, f, p);
    if (request.sampling.samples > 1) print_samples(request.sampling, p);
  }
  return p.accepted ? kExitOk : kExitNo;
}

}  // namespace

int predict_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<PredictFlags>();
  Command command{"sda predict", "sda predict SCENE --active NAME", "simulate one removal and judge it", "scene"};
  command.notes = "\nexit codes: 0 accepted, 1 rejected, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("active", po::value(&f->active), "the object to remove (required)")(
        "cost", po::value(&f->cost_name), "cost to judge by (default: the scene's planner.cost)")(
        "engine", po::value(&f->engine), kEngineHelp)(
        "threshold", po::value(&f->threshold)->notifier([f](double) { f->threshold_given = true; }),
        "accept at or below this cost (default: the scene's planner.threshold)")(
        "trajectory", po::value(&f->trajectory), "write every object's and the gripper's poses at 100 Hz to this CSV")(
        "local", po::bool_switch(&f->local),
        "simulate with only the objects the removal can reach, certified (docs/simulation.md)")(
        "json", po::bool_switch(&f->json), "print the result as JSON")(
        "set", po::value(&f->set)->composing(),
        "NAME=VALUE: a simulation setting (default: the scene's settled_settings)")(
        "samples", po::value(&f->samples)->default_value(1),
        "K > 1: also remove it from K - 1 noisy copies of the perception, each settled, and print the spread")(
        "pose-noise", po::value(&f->pose_noise)->default_value("0,0"),
        "POS,ROT: the copies' noise, σ in metres and degrees (e.g. 0.003,1)")(
        "seed", po::value(&f->seed)->default_value(0), "seeds the copies, as sda plan --samples does")(
        "drops", po::value(&f->drops)->default_value(f->drops),
        "finite (sda plan's default): an object that falls out of the workspace costs its fall and the removal "
        "goes on; infinite (the paper's): the removal fails there, out_of_workspace (docs/costs.md#drops)");
  };
  command.run = [f](const CommandLine& line) {
    if (f->active.empty()) throw UsageError("expected `sda predict SCENE --active NAME`");
    return run_predict(line.vm["scene"].as<std::string>(), *f);
  };
  return run_command(command, args);
}

}  // namespace sda::cli
