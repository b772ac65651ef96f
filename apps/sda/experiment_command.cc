// sda experiment SCENE...: the paper's experiment (§VI) — plan each scene many times from
// perceptions perturbed by the pose noise, and write Table I, the Fig. 4 histograms and a CSV.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"
#include "common/search/perceived_configuration.h"
#include "common/search/pose_sampling.h"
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

// What a run's plan ranked first and second, or why it has none.
void record_plan(const Scene& scene, const Plan& plan, ExperimentRun& r) {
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
    return;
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
      setup.stack.settle(perturbed(perceived_configuration(scene), settings.sampling.noise, random));
  if (settled.status != OutcomeStatus::ok) {
    r.message = "the perturbed perception does not rest: " + settled.message;
    return r;
  }
  settings.sampling.seed = seed;  // the robust samples differ from run to run, too
  Planner planner(scene, dispatcher, settings);
  record_plan(scene, planner.plan(settled.child), r);
  return r;
}

std::string file_name(const std::string& scene) {
  std::string name;
  for (char c : scene) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return name;
}

struct ExperimentFlags {
  int workers = 1, runs = 25;
  std::string out_dir = "experiment";
  bool quiet = false;
  PlannerFlags planner;
};

// Every scene's runs, in order, with a progress line; runs.csv is rewritten after each.
std::vector<ExperimentRun> run_all(const std::vector<std::unique_ptr<PlanRun>>& setups, const ExperimentFlags& f) {
  const bool live = !f.quiet && isatty(STDERR_FILENO);
  std::vector<ExperimentRun> results;
  const auto started = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < setups.size(); ++i) {
    const Scene& scene = setups[i]->scene;
    ThreadPoolDispatcher dispatcher(setups[i]->stack, f.workers);
    for (int run = 0; run < f.runs; ++run) {
      const std::uint64_t seed = mix_seed(text_seed(f.planner.seed, scene.name), static_cast<std::uint64_t>(run));
      results.push_back(run_once(*setups[i], dispatcher, seed, run));
      const ExperimentRun& r = results.back();
      write_text_file(std::filesystem::path(f.out_dir) / "runs.csv",
                      runs_csv(results));  // an interrupted experiment keeps its runs
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const std::string line = "scene " + std::to_string(i + 1) + "/" + std::to_string(setups.size()) + " " +
                               scene.name + "  run " + std::to_string(run + 1) + "/" + std::to_string(f.runs) + "  " +
                               (r.planned ? sequence_label(r.first) : "no plan") + "  elapsed " +
                               std::to_string(static_cast<int>(elapsed)) + " s";
      if (live)
        std::fprintf(stderr, "\r%-100s", line.c_str());
      else if (!f.quiet)
        std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  if (live) std::fprintf(stderr, "\n");
  return results;
}

// The settings a report records, the simulation's to 17 digits.
std::vector<std::pair<std::string, std::string>> recorded_settings(const PlanRun& first, const ExperimentFlags& f) {
  const auto& s = first.settings;
  std::vector<std::pair<std::string, std::string>> recorded = {
      {"runs", std::to_string(f.runs)},         {"pose_noise", f.planner.pose_noise},
      {"seed", std::to_string(f.planner.seed)}, {"samples", std::to_string(s.sampling.samples)},
      {"statistic", f.planner.statistic},       {"search", f.planner.search},
      {"cost", std::string(to_string(s.cost))}, {"drops", std::string(to_string(s.drops))},
      {"top_k", std::to_string(s.top_k)},       {"workers", std::to_string(f.workers)},
      {"engine", first.engine_name()},          {"resolution", std::to_string(s.resolution)}};
  for (const auto& [name, value] : first.settings_table()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    recorded.emplace_back("simulation." + name, text);
  }
  return recorded;
}

void write_experiment(const std::vector<std::unique_ptr<PlanRun>>& setups, const std::vector<ExperimentRun>& results,
                      const ExperimentFlags& f, const std::string& command) {
  std::vector<std::string> names;
  for (const auto& setup : setups) names.push_back(setup->scene.name);
  const std::filesystem::path dir(f.out_dir);
  const std::string table = table1_markdown(names, results);
  const std::string header = "# Table I\n\n`" + command + "`\n\n" + versions_line() + "\n\n";
  write_text_file(dir / "table1.md", header + table);
  write_text_file(dir / "runs.csv", runs_csv(results));
  write_text_file(dir / "experiment.json",
                  experiment_json(command, recorded_settings(*setups.front(), f), names, results));
  std::cout << table << "\n";
  for (const auto& name : names) {
    const std::filesystem::path svg = dir / ("histogram_" + file_name(name) + ".svg");
    write_text_file(svg, histogram_svg(name, results));
    const auto [first, share] = first_action_share(name, results);
    std::printf("%s: most frequent first-ranked sequence in %.0f%% of planned runs, first removal %s in %.0f%% (%s)\n",
                name.c_str(), 100 * modal_share(name, results), first.c_str(), 100 * share, svg.c_str());
  }
  std::cout << "wrote " << (dir / "table1.md").string() << ", runs.csv, experiment.json\n";
}

int run_experiment(const ExperimentFlags& f, const CommandLine& line) {
  if (f.runs < 1 || f.workers < 1) throw UsageError("--runs and --workers must be at least 1");
  if (f.planner.independent_piles) throw UsageError("--piles runs in sda plan and sda-coordinator only");
  refuse_virtual_farm(f.planner, "sda experiment");
  // Every scene loads, and the flags are valid for each, before any work starts.
  std::vector<std::unique_ptr<PlanRun>> setups;
  for (const auto& file : line.vm["scenes"].as<std::vector<std::string>>())
    setups.push_back(std::make_unique<PlanRun>(file, line.vm, f.planner));
  std::filesystem::create_directories(f.out_dir);
  const std::vector<ExperimentRun> results = run_all(setups, f);
  write_experiment(setups, results, f, command_line(line.name, line.args));
  return kExitOk;
}

}  // namespace

int experiment_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<ExperimentFlags>();
  f->planner.default_drops = DropPolicy::infinite;  // the paper's, so that its Table I reproduces
  Command command{"sda experiment", "sda experiment SCENE... --pose-noise POS,ROT",
                  "plan each scene --runs times from perceptions perturbed by --pose-noise", "scenes"};
  command.max_positional = -1;
  command.notes =
      "\nA run's perception is every pose of the scene file perturbed by --pose-noise (seeded by\n"
      "--seed, the scene's name and the run), then settled. With --samples K the planner also samples\n"
      "each node K times with the same noise. Exit codes: 0 done, 2 error.\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("runs", po::value(&f->runs)->default_value(25),
                    "plans per scene, each from its own perturbed perception")(
        "out", po::value(&f->out_dir)->default_value("experiment"),
        "directory for table1.md, runs.csv, histogram_SCENE.svg and experiment.json");
    add_workers_flag(o, f->workers);
    o.add_options()("quiet", po::bool_switch(&f->quiet), "no progress line");
    add_planner_flags(o, f->planner);
  };
  command.run = [f](const CommandLine& line) { return run_experiment(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
