#include "apps/cli/planner_flags.h"

#include <cmath>
#include <cstdlib>

#include "common/search/pose_sampling.h"

namespace po = boost::program_options;

namespace sda::cli {

void add_planner_flags(po::options_description& options, PlannerFlags& flags, bool independent_piles) {
  options.add_options()("engine", po::value(&flags.engine),
                        "physics engine: simbody (the reference), mujoco, or both (sda plan: each node costs the worse "
                        "of the two, and the report flags where they disagree); default: the engine the scene was "
                        "settled with (its settled_with), else simbody")(
      "set", po::value(&flags.set)->composing(),
      "NAME=VALUE: a simulation setting by its report name, e.g. point_contact=0 (repeatable; "
      "docs/simulation.md); default: the scene's settled_settings")(
      "search", po::value(&flags.search)->default_value("best"),
      "best: admissible bound, cheapest child first; paper: the paper's branch-and-bound")(
      "cost", po::value(&flags.cost),
      "pose_shift | path_length | swept_volume | weighted_swept_volume (default: the scene's)")(
      "top-k", po::value(&flags.top_k)->default_value(2),
      "how many best sequences to find exactly (2 adds the runner-up)")(
      "threshold", po::value(&flags.threshold),
      "cost above which a step counts as significant movement (default: the scene's)")(
      "drops", po::value(&flags.drops),
      std::string(flags.default_drops == DropPolicy::finite
                      ? "finite (default): an object that falls out of the workspace costs its fall and leaves the "
                        "pile; infinite (the paper's, and --search paper's default): the order fails there "
                        "(docs/costs.md#drops)"
                      : "infinite (default here, the paper's): an order that makes an object fall out of the "
                        "workspace fails there; finite: the fall is priced and the object leaves the pile "
                        "(docs/costs.md#drops)")
          .c_str())("event-cost", po::value(&flags.event_cost)->default_value(0),
                    "add this to a step's planning cost for each object it drops, lets fall more than 5 cm or "
                    "turns more than 30°, so that orders are chosen for fewer such events (docs/costs.md#events); "
                    "0: displacement alone")(
      "no-cache", "simulate every node, even when a similar configuration was simulated before")(
      "record-trajectories", "keep every step's pose trajectories in the outcomes")(
      "local", "simulate each removal with only the objects it can reach, certified (docs/simulation.md)")(
      "samples", po::value(&flags.samples)->default_value(1),
      "robust planning: simulate each node K times (as perceived, then K-1 with perturbed poses)")(
      "pose-noise", po::value(&flags.pose_noise)->default_value("0,0"),
      "POS,ROT: standard deviations of the perturbation, metres per axis and degrees")(
      "seed", po::value(&flags.seed)->default_value(0), "seed of every perturbation")(
      "statistic", po::value(&flags.statistic)->default_value("mean"),
      "a node's cost over its samples: mean, or qQ for a quantile, e.g. q0.9")(
      "resolution", po::value(&flags.resolution)->default_value(0),
      "round step costs to multiples of this, so that costs equal within it tie and ties go to the object order "
      "(e.g. 0.01; 0: exact)")(
      "gap", po::value(&flags.gap)->default_value(0),
      "stop once the best sequence is within this fraction of the proven lower bound (0: prove the optimum)")(
      "depth", po::value(&flags.depth)->default_value(0),
      "look this many removals ahead, the rest priced at the bound: the best first removals of a "
      "depth-limited search (0: whole orders)")(
      "time-limit", po::value(&flags.time_limit)->default_value(0),
      "[s] stop after this long with the best sequence so far and its proven gap (0: no limit); virtual seconds "
      "with --virtual-workers")(
      "speculation", po::value(&flags.speculation)->default_value(flags.speculation),
      "what idle simulators ask for ahead of the search: bound (the least cost so far plus bound first) or visit "
      "(the order the search will visit); the plan is the same (docs/scaling.md#speculation-order)")(
      "predict-children", po::bool_switch(&flags.predict_children),
      "a removal that moves nothing beyond the similarity tolerance leaves its parent's poses, so that idle "
      "simulators can ask for a child's children before its outcome is back (docs/scaling.md#predicted-children)")(
      "virtual-workers", po::value(&flags.virtual_workers)->default_value(0),
      "plan on a virtual farm of N workers: every job simulated for real, scheduled on a virtual clock "
      "(docs/scaling.md#the-virtual-farm); 0: none")(
      "virtual-latency", po::value(&flags.virtual_latency)->default_value(flags.virtual_latency),
      "[s] each job's dispatch latency on the virtual farm (default: the round trip measured on loopback)")(
      "virtual-job-time", po::value(&flags.virtual_job_time)->default_value(0),
      "[s] every job takes this long on the virtual farm instead of its measured simulation time (0: measured)");
  if (independent_piles)
    options.add_options()("piles", po::bool_switch(&flags.independent_piles),
                          "plan independent piles apart and merge the plans, certified (docs/search.md)");
}

SamplingSettings sampling_flags(int samples, const std::string& pose_noise, std::uint64_t seed) {
  SamplingSettings sampling;
  if (samples < 1 || samples > 1000) throw UsageError("--samples must be in 1..1000");
  sampling.samples = samples;
  try {
    sampling.noise = parse_pose_noise(pose_noise);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--pose-noise: ") + e.what());
  }
  if (samples > 1 && !sampling.noise.any())
    throw UsageError("--samples " + std::to_string(samples) + " needs a --pose-noise above 0,0");
  sampling.seed = seed;
  return sampling;
}

namespace {

// Robust planning: --samples, --pose-noise, --seed and --statistic.
SamplingSettings sampling_settings(const PlannerFlags& flags) {
  SamplingSettings sampling = sampling_flags(flags.samples, flags.pose_noise, flags.seed);
  if (flags.statistic == "mean") {
    sampling.statistic = SampleStatistic::mean;
  } else {
    char* end = nullptr;
    const double q =
        flags.statistic.size() > 1 && flags.statistic[0] == 'q' ? std::strtod(flags.statistic.c_str() + 1, &end) : -1;
    if (!end || *end != '\0' || !(q > 0 && q <= 1))
      throw UsageError("--statistic must be mean or qQ with 0 < Q ≤ 1 (e.g. q0.9), not '" + flags.statistic + "'");
    sampling.statistic = SampleStatistic::quantile;
    sampling.quantile = q;
  }
  return sampling;
}

// When the search stops: --gap, --time-limit, --resolution and --depth.
void set_termination(const PlannerFlags& flags, PlannerSettings& s) {
  if (!(flags.gap >= 0 && flags.gap < 1)) throw UsageError("--gap must be in [0, 1), e.g. 0.01 for 1 %");
  if (!(flags.time_limit >= 0) || !std::isfinite(flags.time_limit))
    throw UsageError("--time-limit must be a number of seconds, 0 for none");
  s.gap = flags.gap;
  if (!(flags.resolution >= 0 && flags.resolution <= 10))
    throw UsageError("--resolution must be a cost step in [0, 10], e.g. 0.01 (0: exact costs)");
  s.resolution = flags.resolution;
  if (flags.time_limit > 0) s.time_limit = flags.time_limit;
  if (flags.depth < 0 || flags.depth > 999) throw UsageError("--depth must be in 0..999 (0: whole orders)");
  s.horizon = flags.depth;
}

}  // namespace

po::variables_map parse_planner_flags(const std::vector<std::string>& flags, PlannerFlags& planner) {
  po::options_description options;
  add_planner_flags(options, planner);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(flags).options(options).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return vm;
}

PlannerSettings planner_settings(const Scene& scene, const po::variables_map& vm, const PlannerFlags& flags) {
  const std::optional<SearchMode> mode = parse_search_mode(flags.search);
  if (!mode) throw UsageError("--search must be best or paper, not '" + flags.search + "'");
  if (flags.top_k < 1) throw UsageError("--top-k must be at least 1");
  PlannerSettings s;
  s.mode = *mode;
  s.cost = scene.planner.cost;
  if (vm.count("cost")) {
    const auto kind = parse_cost_kind(flags.cost);
    if (!kind) throw UsageError("--cost: unknown cost '" + flags.cost + "'");
    s.cost = *kind;
  }
  s.weights = scene.planner.weights;
  if (flags.drops.empty()) {
    s.drops = s.mode == SearchMode::paper ? DropPolicy::infinite : flags.default_drops;
  } else if (auto drops = parse_drop_policy(flags.drops)) {
    s.drops = *drops;
  } else {
    throw UsageError("--drops must be finite or infinite, not '" + flags.drops + "'");
  }
  if (!(flags.event_cost >= 0 && flags.event_cost <= 1000))
    throw UsageError("--event-cost must be a cost per event in [0, 1000] (0: none)");
  s.event_cost = flags.event_cost;
  s.top_k = flags.top_k;
  s.threshold = vm.count("threshold") ? flags.threshold : scene.planner.threshold;
  s.use_cache = !vm.count("no-cache");
  s.record_trajectories = vm.count("record-trajectories") > 0;
  s.local = vm.count("local") > 0;
  // "both" (sda plan only) plans on Simbody's jobs, each also simulated on MuJoCo (PlanRun).
  s.engine = jobs_engine(engine_choice(flags, scene));
  s.sampling = sampling_settings(flags);
  if (flags.speculation != "bound" && flags.speculation != "visit")
    throw UsageError("--speculation must be bound or visit, not '" + flags.speculation + "'");
  s.speculation = flags.speculation == "bound" ? SpeculationOrder::bound : SpeculationOrder::visit;
  s.predict_children = flags.predict_children;
  set_termination(flags, s);
  return s;
}

EngineChoice engine_choice(const PlannerFlags& flags, const Scene& scene) {
  const std::string name = engine_or_scenes(flags.engine, scene.settled_with);
  if (const auto choice = parse_engine_choice(name)) return *choice;
  throw UsageError("--engine must be simbody, mujoco or both, not '" + name + "'");
}

std::optional<VirtualFarmSettings> virtual_farm_settings(const PlannerFlags& flags, int threads) {
  if (flags.virtual_workers == 0) return std::nullopt;
  if (flags.virtual_workers < 1 || flags.virtual_workers > 1000000)
    throw UsageError("--virtual-workers must be in 1..1000000 (0: no virtual farm)");
  if (!(flags.virtual_latency >= 0 && flags.virtual_latency <= 60))
    throw UsageError("--virtual-latency must be a number of seconds in [0, 60]");
  if (!(flags.virtual_job_time >= 0 && flags.virtual_job_time <= 3600))
    throw UsageError("--virtual-job-time must be a number of seconds in [0, 3600] (0: measured)");
  return VirtualFarmSettings{flags.virtual_workers, threads, flags.virtual_latency, flags.virtual_job_time};
}

void refuse_virtual_farm(const PlannerFlags& flags, const std::string& command) {
  if (flags.virtual_workers != 0)
    throw UsageError("--virtual-workers runs in sda plan, execute and benchmark, not yet in " + command);
}

}  // namespace sda::cli
