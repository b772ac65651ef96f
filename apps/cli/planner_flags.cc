#include "apps/cli/planner_flags.h"

namespace po = boost::program_options;

namespace sda::cli {

void add_planner_flags(po::options_description& options, PlannerFlags& flags) {
  options.add_options()("search", po::value(&flags.search)->default_value("best"),
                        "best: admissible bound, cheapest child first; paper: the paper's branch-and-bound")(
      "cost", po::value(&flags.cost),
      "pose_shift | path_length | swept_volume | weighted_swept_volume (default: the scene's)")(
      "top-k", po::value(&flags.top_k)->default_value(2),
      "how many best sequences to find exactly (2 adds the runner-up)")(
      "threshold", po::value(&flags.threshold),
      "cost above which a step counts as significant movement (default: the scene's)")(
      "no-cache", "simulate every node, even when a similar configuration was simulated before")(
      "record-trajectories", "keep every step's pose trajectories in the outcomes");
}

PlannerSettings planner_settings(const Scene& scene, const po::variables_map& vm, const PlannerFlags& flags) {
  if (flags.search != "best" && flags.search != "paper")
    throw UsageError("--search must be best or paper, not '" + flags.search + "'");
  if (flags.top_k < 1) throw UsageError("--top-k must be at least 1");
  PlannerSettings s;
  s.mode = flags.search == "paper" ? SearchMode::paper : SearchMode::best;
  s.cost = scene.planner.cost;
  if (vm.count("cost")) {
    const auto kind = parse_cost_kind(flags.cost);
    if (!kind) throw UsageError("--cost: unknown cost '" + flags.cost + "'");
    s.cost = *kind;
  }
  s.weights = scene.planner.weights;
  s.top_k = flags.top_k;
  s.threshold = vm.count("threshold") ? flags.threshold : scene.planner.threshold;
  s.use_cache = !vm.count("no-cache");
  s.record_trajectories = vm.count("record-trajectories") > 0;
  return s;
}

}  // namespace sda::cli
