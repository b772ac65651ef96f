// sda benchmark: every policy closed-loop on the same generated piles, and how much each damaged.
#include <unistd.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/run_guarded.h"
#include "apps/cli/scene_arguments.h"
#include "apps/cli/simulator_farm.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/search/sampling_simulator.h"
#include "common/search/seeded_random.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/benchmark_results.h"
#include "coordinator/report/experiment_results.h"
#include "worker/generator/pile_generator.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::pair<int, int> object_range(const std::string& text) {
  int a = 0, b = 0;
  char dash = 0;
  std::istringstream in(text);
  if (!(in >> a)) throw UsageError("--objects must be N or A-B, e.g. 6-10, not '" + text + "'");
  b = a;
  if (in >> dash && (dash != '-' || !(in >> b)))
    throw UsageError("--objects must be N or A-B, e.g. 6-10, not '" + text + "'");
  if (a < 1 || b > 40 || a > b) throw UsageError("--objects must lie in 1..40 with A ≤ B, not '" + text + "'");
  return {a, b};
}

constexpr int kPileDraws = 5;  // seeds tried for one pile before it is reported as not made

std::string minutes(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, seconds < 120 ? "%.0f s" : "%.0f min", seconds < 120 ? seconds : seconds / 60);
  return text;
}

// One policy's closed-loop run on one pile; empty when a signal stopped it before its end.
std::optional<BenchmarkRun> run_policy(const PlanRun& run, const Outcome& settled, const std::string& policy,
                                       int workers, ExecutionSettings settings, std::uint64_t seed, bool reuse) {
  const SamplingSimulator sampling(run.engine());
  settings.interrupt = &stop_on_signals();
  const PolicyChoice choice = policy_from_flag(policy);
  PlannerSettings planner_settings = with_policy_depth(run.settings, choice);
  planner_settings.interrupt = settings.interrupt;  // sda's searches stop at once too
  const std::unique_ptr<JobDispatcher> dispatcher =
      simulator_farm(sampling, workers, run.planner_flags, planner_settings);
  const auto chosen = make_policy(choice.kind, {&run.scene, dispatcher.get(), planner_settings, seed, reuse});
  const Execution e = execute(run.scene, settled.child, *run.simulator, *chosen, settings);
  if (e.interrupted) return std::nullopt;
  BenchmarkRun r;
  r.policy = policy;
  r.excess = e.excess;
  r.events = e.events;
  r.drops = e.drops;
  r.emptied = e.emptied;
  r.left = static_cast<int>(e.left.size());
  r.decisions = static_cast<int>(e.steps.size());
  r.planning_time = e.planning_time;
  r.simulations = e.simulations;
  r.reused = e.reused;
  r.wall_time = e.wall_time;
  r.predicted_attempts = e.predicted_attempts;
  r.prediction_error = e.prediction_error;
  r.prediction_bias = e.prediction_bias;
  return r;
}

// table.md, summary.csv, runs.csv, damage.svg and benchmark.json; the table also to stdout.
void write_outputs(const std::filesystem::path& dir, const std::string& command,
                   const std::vector<std::pair<std::string, std::string>>& recorded,
                   const std::vector<std::string>& names, const std::vector<BenchmarkRun>& runs) {
  const std::string table = benchmark_markdown(names, runs);
  write_text_file(dir / "table.md",
                  "# Policies on generated piles\n\n`" + command + "`\n\n" + versions_line() + "\n\n" + table);
  write_text_file(dir / "summary.csv", benchmark_summary_csv(names, runs));
  write_text_file(dir / "runs.csv", benchmark_runs_csv(runs));
  write_text_file(dir / "damage.svg", damage_svg(names, runs));
  write_text_file(dir / "benchmark.json", benchmark_json(command, recorded, names, runs));
  std::cout << table << "\nwrote " << (dir / "table.md").string() << ", summary.csv, runs.csv, damage.svg, "
            << "benchmark.json\n";
}

// What a benchmark was started with, written next to its runs: its arguments less --resume.
constexpr const char* kStartedBy = "started-by.txt";
std::string started_by(const std::vector<std::string>& args) {
  std::string text;
  for (const auto& a : args)
    if (a != "--resume") text += a + "\n";
  return text;
}

// --resume: the runs of OUT/runs.csv, if they were made with these flags; the pairs they hold
// are not run again. Throws UsageError otherwise.
std::vector<BenchmarkRun> resumed_runs(const std::filesystem::path& dir, const std::vector<std::string>& args) {
  const std::filesystem::path csv = dir / "runs.csv", by = dir / kStartedBy;
  if (!std::filesystem::is_regular_file(csv) || !std::filesystem::is_regular_file(by))
    throw UsageError("--resume: " + dir.string() + " holds no runs.csv and " + kStartedBy +
                     " of a benchmark to continue");
  if (read_text_file(by) != started_by(args))
    throw UsageError("--resume: " + by.string() +
                     " says the benchmark was started with other flags; resume it "
                     "with the same ones, or give another --out");
  std::vector<BenchmarkRun> runs = benchmark_runs_from_csv(read_text_file(csv));
  std::cerr << "resuming: " << runs.size() << " runs kept from " << csv.string() << "\n";
  return runs;
}

// --summarise: the outputs again from runs.csv alone, over the piles every policy finished.
int summarise_runs(const std::filesystem::path& dir, const std::vector<std::string>& names,
                   const std::string& command) {
  const std::vector<BenchmarkRun> all = benchmark_runs_from_csv(read_text_file(dir / "runs.csv"));
  const std::vector<BenchmarkRun> runs = complete_piles(names, all);
  int piles = 0;
  for (const auto& r : runs) piles = std::max(piles, r.pile);
  std::cerr << "summarising " << runs.size() << " of " << all.size() << " runs in " << (dir / "runs.csv").string()
            << ": the piles every policy finished\n";
  write_outputs(dir, command, {{"summarised_from", (dir / "runs.csv").string()}, {"runs", std::to_string(runs.size())}},
                names, runs);
  return kExitOk;
}

}  // namespace

int benchmark_command(const std::vector<std::string>& args) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int workers = cores, piles = 50;
  std::string objects = "6-10", kind = "container", mix, policies = "sda,greedy,top-first,front-first,random";
  std::string noise = "0.003,1", replan = "always", out_dir = "benchmark";
  PlannerFlags flags;
  flags.engine = "mujoco";  // the piles are generated and settled in MuJoCo (sda scene generate)
  flags.time_limit = 4;     // [s] per decision: a robot waits seconds, not minutes, for its next move
  po::options_description options(
      "sda benchmark — every policy closed-loop on the same generated piles: the damage each does");
  options.add_options()("help,h", "print this help")("piles", po::value(&piles)->default_value(piles),
                                                     "generated piles")(
      "objects", po::value(&objects)->default_value(objects), "objects per pile: N, or A-B drawn per pile")(
      "kind", po::value(&kind)->default_value(kind), "container or shelf")(
      "mix", po::value(&mix), "kinds of object, e.g. cartons,cans,boxes (sda scene generate)")(
      "policies", po::value(&policies)->default_value(policies), "the policies to run, comma-separated")(
      "perception-noise", po::value(&noise)->default_value(noise), "POS,ROT at every perception (sda execute)")(
      "replan", po::value(&replan)->default_value(replan), "always or never (sda execute)")(
      "no-reuse", "sda: no warm start from earlier decisions' outcomes")(
      "workers", po::value(&workers)->default_value(cores), "simulator threads for each policy")(
      "out", po::value(&out_dir)->default_value(out_dir),
      "directory for table.md, summary.csv, runs.csv, damage.svg, benchmark.json and piles/")(
      "summarise",
      "write the outputs again from OUT/runs.csv alone (of a benchmark stopped early), over "
      "the piles every one of --policies finished")(
      "resume",
      "continue a benchmark stopped early: keep OUT/runs.csv's runs and run only the (pile, policy) pairs "
      "it lacks; the other flags must be the ones it was started with");
  add_planner_flags(options, flags, false);
  po::variables_map vm;
  try {
    vm = parse_arguments(args, options, "unexpected", 0);
  } catch (const po::error& e) {
    std::cerr << "sda benchmark: " << e.what() << "\n" << options;
    return kExitError;
  }
  if (vm.count("help")) {
    std::cout << options
              << "\nPile i is generated with seed mix(--seed, i); every policy starts from the same settled pile and\n"
                 "the same first perception. --time-limit bounds each of sda's searches. SIGINT or SIGTERM stops it\n"
                 "after the step under way, with the table of the piles it finished. Exit codes: 0 done, 2 error,\n"
                 "3 stopped by a signal (go on with --resume).\n";
    return kExitOk;
  }
  return run_guarded("sda benchmark", [&] {
    if (piles < 1 || piles > 10000) throw UsageError("--piles must be in 1..10000");
    if (workers < 1) throw UsageError("--workers must be at least 1");
    const auto [fewest, most] = object_range(objects);
    const std::vector<std::string> names = split(policies);
    if (names.empty()) throw UsageError("--policies names none");
    for (const auto& p : names) policy_from_flag(p);
    pile_request(kind, fewest, mix, flags.seed, flags.engine);  // checks --kind, --mix and --engine first
    const std::filesystem::path dir(out_dir);
    if (vm.count("summarise")) return summarise_runs(dir, names, command_line("sda benchmark", args));
    std::filesystem::create_directories(dir / "piles");
    const std::string command = command_line("sda benchmark", args);
    const bool live = isatty(STDERR_FILENO);
    std::vector<BenchmarkRun> runs;
    if (vm.count("resume")) runs = resumed_runs(dir, args);
    write_text_file(dir / kStartedBy, started_by(args));
    std::set<std::pair<int, std::string>> done_before;
    for (const auto& r : runs) done_before.emplace(r.pile, r.policy);
    const auto started = std::chrono::steady_clock::now();
    const int total = piles * static_cast<int>(names.size()) - static_cast<int>(runs.size());
    int done_now = 0;
    const std::atomic<bool>& stop = stop_on_signals();
    for (int i = 0; i < piles && !stop; ++i) {
      const bool all_done = std::all_of(names.begin(), names.end(), [&](const std::string& p) {
        return done_before.count({i + 1, p}) > 0;
      });
      if (all_done) continue;
      const std::uint64_t seed = mix_seed(flags.seed, static_cast<std::uint64_t>(i));
      const int n = fewest + static_cast<int>(seed % static_cast<std::uint64_t>(most - fewest + 1));
      char file_name[32];
      std::snprintf(file_name, sizeof file_name, "pile_%03d.yaml", i + 1);
      const std::filesystem::path file = dir / "piles" / file_name;
      // A draw with no room for its last objects, that the loader refuses, or that does not come
      // to rest in the benchmark's engine is drawn again with the next seed, so that the
      // benchmark has every pile it asks for; the scene's name records the seed that made it.
      std::string error;
      std::unique_ptr<PlanRun> run;
      Outcome settled;
      for (int draw = 0; draw < kPileDraws; ++draw) {
        try {
          const std::uint64_t pile_seed = draw == 0 ? seed : mix_seed(seed, static_cast<std::uint64_t>(draw));
          const GeneratedPile pile = generate_pile(pile_request(kind, n, mix, pile_seed, flags.engine));
          const std::string yaml = scene_yaml(pile.scene);
          // A carton that slid out of the container's mouth can end reaching out of the
          // workspace: the loader refuses such a pile, and it is drawn again.
          parse_scene(yaml, file.string(), dir / "piles");
          write_text_file(file, yaml);
          run = std::make_unique<PlanRun>(file.string(), vm, flags);
          settled = run->settle_root();  // a shelf product balanced on an edge may not rest
          error.clear();
          break;
        } catch (const std::exception& e) {  // SceneError, and UsageError from a pile that does not rest
          error = e.what();
          run.reset();
        }
      }
      for (const auto& policy : names) {
        if (done_before.count({i + 1, policy})) continue;
        if (stop) break;
        BenchmarkRun r;
        if (error.empty()) {
          const ExecutionSettings settings = execution_settings(*run, noise, replan, seed);
          std::optional<BenchmarkRun> whole =
              run_policy(*run, settled, policy, workers, settings, seed, !vm.count("no-reuse"));
          if (!whole) break;  // a signal: this run is not kept, and --resume runs it again
          r = std::move(*whole);
        } else {
          r.policy = policy;
          r.error = error;
        }
        r.pile = i + 1;
        r.scene_file = std::string("piles/") + file_name;
        r.objects = n;
        runs.push_back(r);
        write_text_file(dir / "runs.csv", benchmark_runs_csv(runs));  // an interrupted benchmark keeps its runs
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const int done = ++done_now;
        char line[256];
        // A run that could not empty its pile says so: its excess counts only what it took out.
        const std::string stuck = r.emptied || !r.error.empty() ? "" : ", stuck: " + std::to_string(r.left) + " left";
        std::snprintf(line, sizeof line,
                      "pile %d/%d (%d objects) %-11s excess %7.3f, %d events%s  elapsed %s, ≈ %s left", i + 1, piles, n,
                      policy.c_str(), r.excess, r.events, stuck.c_str(), minutes(elapsed).c_str(),
                      minutes(elapsed / done * (total - done)).c_str());
        if (live)
          std::fprintf(stderr, "\r%-110s", line);
        else
          std::fprintf(stderr, "%s%s\n", line, r.error.empty() ? "" : ("  (" + r.error + ")").c_str());
      }
    }
    if (live) std::fprintf(stderr, "\n");
    if (stop) {
      // Stopped by a signal: the table over the piles every policy finished; runs.csv keeps
      // every whole run, and --resume goes on from there.
      runs = complete_piles(names, runs);
      std::set<int> finished;
      for (const auto& r : runs) finished.insert(r.pile);
      write_outputs(dir, command, {{"interrupted", "yes"}, {"piles_finished", std::to_string(finished.size())}}, names,
                    runs);
      std::cerr << "sda benchmark: interrupted after " << finished.size() << " of " << piles
                << " piles (the table is theirs); go on with:\n  " << command << " --resume\n";
      return kExitUnproven;
    }
    std::vector<std::pair<std::string, std::string>> recorded = {
        {"piles", std::to_string(piles)},
        {"objects", objects},
        {"kind", kind},
        {"mix", mix.empty() ? "default" : mix},
        {"policies", policies},
        {"perception_noise", noise},
        {"replan", replan},
        {"seed", std::to_string(flags.seed)},
        {"engine", flags.engine},
        {"time_limit_s", std::to_string(flags.time_limit)},
        {"virtual_workers", std::to_string(flags.virtual_workers)},
        {"gap", std::to_string(flags.gap)},
        {"search", flags.search},
        {"workers", std::to_string(workers)},
        {"reuse", vm.count("no-reuse") ? "no" : "yes"},
        {"drops", !flags.drops.empty()      ? flags.drops
                  : flags.search == "paper" ? "infinite"
                                            : "finite"}};
    // Resumed runs came first: every pile's runs together again, in --policies order.
    const auto rank = [&](const std::string& p) { return std::find(names.begin(), names.end(), p) - names.begin(); };
    std::stable_sort(runs.begin(), runs.end(), [&](const BenchmarkRun& a, const BenchmarkRun& b) {
      return a.pile != b.pile ? a.pile < b.pile : rank(a.policy) < rank(b.policy);
    });
    write_outputs(dir, command, recorded, names, runs);
    return kExitOk;
  });
}

}  // namespace sda::cli
