// sda experiment SCENE...: the paper's experiment (§VI) — plan each scene many times from
// perceptions perturbed by the pose noise, and write Table I, the Fig. 4 histograms and a CSV.
#include <unistd.h>

#include <boost/program_options.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "apps/sda/commands.h"
#include "common/search/perceived_configuration.h"
#include "common/search/pose_sampling.h"
#include "common/search/sampling_simulator.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/experiment_results.h"
#include "coordinator/search/planner.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

std::vector<std::string> names_of(const Scene& scene, const std::vector<int>& order) {
  std::vector<std::string> names;
  for (int i : order) names.push_back(scene.objects[i].name);
  return names;
}

// One planning run from a perception perturbed with the run's own seed.
ExperimentRun run_once(const PlanRun& setup, JobDispatcher& dispatcher, std::uint64_t seed, int run) {
  const Scene& scene = setup.scene;
  PlannerSettings settings = setup.settings;
  ExperimentRun r;
  r.scene = scene.name;
  r.run = run;
  r.seed = seed;
  r.first_cost = r.second_cost = r.first_per_node = r.second_per_node = NAN;
  SeededRandom random(seed);
  const Outcome settled =
      setup.simulator->settle(perturbed(perceived_configuration(scene), settings.sampling.noise, random));
  if (settled.status != OutcomeStatus::ok) {
    r.message = "the perturbed perception does not rest: " + settled.message;
    return r;
  }
  settings.sampling.seed = seed;  // the robust samples differ from run to run, too
  Planner planner(scene, dispatcher, settings);
  const Plan plan = planner.plan(settled.child);
  r.statistics = plan.statistics;
  r.wall_time = plan.wall_time;
  const double steps = static_cast<double>(scene.objects.size()) - 1;
  if (plan.ranked.empty()) {
    r.message = "every removal order has an infinite-cost step";
    if (plan.partial && !plan.partial->taken.order.empty()) {
      r.message += "; the most that can be taken out is " + std::to_string(plan.partial->taken.order.size()) + " of " +
                   std::to_string(scene.objects.size()) + ":";
      for (const std::string& name : names_of(scene, plan.partial->taken.order)) r.message += " " + name;
    }
    return r;
  }
  r.planned = true;
  r.first = names_of(scene, plan.ranked[0].order);
  r.first_cost = plan.ranked[0].cost;
  r.first_per_node = steps > 0 ? r.first_cost / steps : 0;
  if (plan.ranked.size() > 1) {
    r.second = names_of(scene, plan.ranked[1].order);
    r.second_cost = plan.ranked[1].cost;
    r.second_per_node = steps > 0 ? r.second_cost / steps : 0;
  }
  return r;
}

std::string file_name(const std::string& scene) {
  std::string name;
  for (char c : scene) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return name;
}

}  // namespace

int experiment_command(const std::vector<std::string>& args) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int workers = cores, runs = 25;
  std::string out_dir = "experiment";
  PlannerFlags flags;
  po::options_description options(
      "sda experiment SCENE... — plan each scene --runs times from perceptions perturbed by --pose-noise");
  options.add_options()("help,h", "print this help")("runs", po::value(&runs)->default_value(25),
                                                     "plans per scene, each from its own perturbed perception")(
      "out", po::value(&out_dir)->default_value("experiment"),
      "directory for table1.md, runs.csv, histogram_SCENE.svg and experiment.json")(
      "workers", po::value(&workers)->default_value(cores), "simulator threads (default: the core count)")(
      "quiet", "no progress line");
  flags.default_drops = DropPolicy::infinite;  // the paper's, so that its Table I reproduces
  add_planner_flags(options, flags);
  po::variables_map vm;
  try {
    vm = parse_arguments(args, options, "scenes", -1);
  } catch (const po::error& e) {
    std::cerr << "sda experiment: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options
              << "\nA run's perception is every pose of the scene file perturbed by --pose-noise (seeded by\n"
              << "--seed, the scene's name and the run), then settled. With --samples K the planner also samples\n"
              << "each node K times with the same noise. Exit codes: 0 done, 2 error.\n";
    return kExitOk;
  }
  if (!vm.count("scenes")) {
    std::cerr << "sda experiment: expected `sda experiment SCENE... --pose-noise POS,ROT`\n" << options;
    return kExitError;
  }
  if (runs < 1 || workers < 1) {
    std::cerr << "sda experiment: --runs and --workers must be at least 1\n";
    return kExitError;
  }
  return run_guarded("sda experiment", [&] {
    if (flags.independent_piles) throw UsageError("--piles runs in sda plan only");
    // Every scene loads, and the flags are valid for each, before any work starts.
    std::vector<std::unique_ptr<PlanRun>> setups;
    refuse_virtual_farm(flags, "sda experiment");
    for (const auto& file : vm["scenes"].as<std::vector<std::string>>())
      setups.push_back(std::make_unique<PlanRun>(file, vm, flags));
    std::filesystem::create_directories(out_dir);

    const std::string command = command_line("sda experiment", args);
    const bool live = !vm.count("quiet") && isatty(STDERR_FILENO);
    std::vector<ExperimentRun> results;
    std::vector<std::string> names;
    const auto started = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < setups.size(); ++i) {
      const Scene& scene = setups[i]->scene;
      names.push_back(scene.name);
      const SamplingSimulator sampling(setups[i]->engine());
      ThreadPoolDispatcher dispatcher(sampling, workers);
      for (int run = 0; run < runs; ++run) {
        const std::uint64_t seed = mix_seed(text_seed(flags.seed, scene.name), static_cast<std::uint64_t>(run));
        results.push_back(run_once(*setups[i], dispatcher, seed, run));
        const ExperimentRun& r = results.back();
        write_text_file(std::filesystem::path(out_dir) / "runs.csv",
                        runs_csv(results));  // an interrupted experiment keeps its runs
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const std::string line = "scene " + std::to_string(i + 1) + "/" + std::to_string(setups.size()) + " " +
                                 scene.name + "  run " + std::to_string(run + 1) + "/" + std::to_string(runs) + "  " +
                                 (r.planned ? sequence_label(r.first) : "no plan") + "  elapsed " +
                                 std::to_string(static_cast<int>(elapsed)) + " s";
        if (live)
          std::fprintf(stderr, "\r%-100s", line.c_str());
        else if (!vm.count("quiet"))
          std::fprintf(stderr, "%s\n", line.c_str());
      }
    }
    if (live) std::fprintf(stderr, "\n");

    const std::filesystem::path dir(out_dir);
    const std::string table = table1_markdown(names, results);
    const auto& s = setups.front()->settings;
    std::vector<std::pair<std::string, std::string>> recorded = {{"runs", std::to_string(runs)},
                                                                 {"pose_noise", flags.pose_noise},
                                                                 {"seed", std::to_string(flags.seed)},
                                                                 {"samples", std::to_string(s.sampling.samples)},
                                                                 {"statistic", flags.statistic},
                                                                 {"search", flags.search},
                                                                 {"cost", std::string(to_string(s.cost))},
                                                                 {"drops", std::string(to_string(s.drops))},
                                                                 {"top_k", std::to_string(s.top_k)},
                                                                 {"workers", std::to_string(workers)},
                                                                 {"engine", setups.front()->engine_name()},
                                                                 {"resolution", std::to_string(s.resolution)}};
    for (const auto& [name, value] : setups.front()->settings_table()) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", value);
      recorded.emplace_back("simulation." + name, text);
    }
    std::string header = "# Table I\n\n`" + command + "`\n\n" + versions_line() + "\n\n";
    write_text_file(dir / "table1.md", header + table);
    write_text_file(dir / "runs.csv", runs_csv(results));
    write_text_file(dir / "experiment.json", experiment_json(command, recorded, names, results));
    std::cout << table << "\n";
    for (const auto& name : names) {
      const std::filesystem::path svg = dir / ("histogram_" + file_name(name) + ".svg");
      write_text_file(svg, histogram_svg(name, results));
      const auto [first, share] = first_action_share(name, results);
      std::printf(
          "%s: most frequent first-ranked sequence in %.0f%% of planned runs, first removal %s in %.0f%% (%s)\n",
          name.c_str(), 100 * modal_share(name, results), first.c_str(), 100 * share, svg.c_str());
    }
    std::cout << "wrote " << (dir / "table1.md").string() << ", runs.csv, experiment.json\n";
    return kExitOk;
  });
}

}  // namespace sda::cli
