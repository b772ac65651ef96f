// sda benchmark: every policy closed-loop on the same generated piles, and how much each damaged.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "apps/cli/command.h"
#include "apps/cli/generated_pile_file.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/simulator_farm.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/search/seeded_random.h"
#include "common/search/thread_pool_dispatcher.h"
#include "common/util/text_file.h"
#include "coordinator/report/benchmark_merge.h"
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
  settings.interrupt = &stop_on_signals();
  const PolicyChoice choice = policy_from_flag(policy);
  PlannerSettings planner_settings = with_policy_depth(run.settings, choice);
  planner_settings.interrupt = settings.interrupt;  // sda's searches stop at once too
  const std::unique_ptr<JobDispatcher> dispatcher =
      simulator_farm(run.stack, workers, run.planner_flags, planner_settings);
  const auto chosen = make_policy(choice.kind, {&run.scene, dispatcher.get(), planner_settings, seed, reuse});
  const Execution e = execute(run.scene, settled.child, run.stack.reference(), *chosen, settings);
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
  r.perceived_truth = e.perceived_truth;
  return r;
}

// table.md, summary.csv, runs.csv, damage.svg and benchmark.json; the table also to stdout.
// `with_runs`: runs.csv too (not when the runs are a subset of it, as --summarise's).
void write_outputs(const std::filesystem::path& dir, const std::string& command,
                   const std::vector<std::pair<std::string, std::string>>& recorded,
                   const std::vector<std::string>& names, const std::vector<BenchmarkRun>& runs,
                   bool with_runs = true) {
  const std::string table = benchmark_markdown(names, runs);
  write_text_file(dir / "table.md",
                  "# Policies on generated piles\n\n`" + command + "`\n\n" + versions_line() + "\n\n" + table);
  write_text_file(dir / "summary.csv", benchmark_summary_csv(names, runs));
  if (with_runs) write_text_file(dir / "runs.csv", benchmark_runs_csv(runs));
  write_text_file(dir / "damage.svg", damage_svg(names, runs));
  write_text_file(dir / "benchmark.json", benchmark_json(command, recorded, names, runs));
  std::cout << table << "\nwrote " << (dir / "table.md").string() << ", summary.csv, "
            << (with_runs ? "runs.csv, " : "") << "damage.svg, benchmark.json\n";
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

// --summarise: the outputs again from runs.csv alone, over the piles every policy finished;
// runs.csv keeps every run, so that --resume still continues the rest.
int summarise_runs(const std::filesystem::path& dir, const std::vector<std::string>& names,
                   const std::string& command) {
  const std::vector<BenchmarkRun> all = benchmark_runs_from_csv(read_text_file(dir / "runs.csv"));
  const std::vector<BenchmarkRun> runs = complete_piles(names, all);
  int piles = 0;
  for (const auto& r : runs) piles = std::max(piles, r.pile);
  std::cerr << "summarising " << runs.size() << " of " << all.size() << " runs in " << (dir / "runs.csv").string()
            << ": the piles every policy finished\n";
  write_outputs(dir, command, {{"summarised_from", (dir / "runs.csv").string()}, {"runs", std::to_string(runs.size())}},
                names, runs, false);
  return kExitOk;
}

// --compare: the runs of several benchmarks of the same piles in one table, each later folder's
// search runs named by the flags it was started with beyond the first's.
int compare_runs(const std::vector<std::string>& dirs, const std::filesystem::path& out, const std::string& command) {
  if (dirs.size() < 2) throw UsageError("--compare needs two benchmark folders at least");
  std::vector<BenchmarkFolder> folders;
  for (const auto& d : dirs) {
    // The table goes to --out: into a compared folder it would overwrite that benchmark's runs.
    if (std::filesystem::weakly_canonical(d) == std::filesystem::weakly_canonical(out))
      throw UsageError("--compare: --out " + out.string() + " is one of the folders compared; give another --out");
    const std::filesystem::path csv = std::filesystem::path(d) / "runs.csv", by = std::filesystem::path(d) / kStartedBy;
    if (!std::filesystem::is_regular_file(csv) || !std::filesystem::is_regular_file(by))
      throw UsageError("--compare: " + d + " holds no runs.csv and " + kStartedBy + " of a benchmark");
    BenchmarkFolder f;
    f.name = std::filesystem::path(d).lexically_normal().filename().string();
    if (f.name.empty()) f.name = std::filesystem::path(d).lexically_normal().parent_path().filename().string();
    std::istringstream lines(read_text_file(by));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) f.started_by.push_back(line);
    try {
      f.runs = benchmark_runs_from_csv(read_text_file(csv));
    } catch (const std::invalid_argument& e) {
      throw UsageError("--compare: " + csv.string() + ": " + e.what());
    }
    folders.push_back(std::move(f));
  }
  MergedBenchmarks merged;
  try {
    merged = merge_benchmarks(folders);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--compare: ") + e.what());
  }
  for (const auto& note : merged.notes) std::cerr << "note: " << note << "; the first is kept\n";
  const std::vector<BenchmarkRun> runs = complete_piles(merged.policies, merged.runs);
  std::set<int> piles;
  for (const auto& r : runs) piles.insert(r.pile);
  std::cerr << "comparing " << merged.policies.size() << " policies over the " << piles.size()
            << " piles every one of them finished\n";
  std::filesystem::create_directories(out);
  std::string compared;
  for (const auto& d : dirs) compared += (compared.empty() ? "" : ",") + d;
  write_outputs(out, command, {{"compared", compared}, {"piles", std::to_string(piles.size())}}, merged.policies, runs);
  return kExitOk;
}

struct BenchmarkFlags {
  int workers = 1, piles = 50;
  std::string objects = "6-10", kind = "container", mix, policies = "sda,greedy,top-first,front-first,random";
  std::string noise = "0.003,1", replan = "always", out_dir = "benchmark";
  int perception_draws = ExecutionSettings{}.perception_draws;
  bool no_reuse = false, summarise = false, resume = false;
  std::vector<std::string> compare;  // benchmark folders
  PlannerFlags planner;
};

// The flags checked once, before any pile is made.
struct Benchmark {
  const BenchmarkFlags& f;
  const CommandLine& line;
  int fewest = 0, most = 0;
  std::vector<std::string> names;  // the policies
  std::filesystem::path dir;
  std::string command;
};

Benchmark checked(const BenchmarkFlags& f, const CommandLine& line) {
  if (f.piles < 1 || f.piles > 10000) throw UsageError("--piles must be in 1..10000");
  check_workers(f.workers);
  check_perception_draws(f.perception_draws);
  Benchmark b{f, line, 0, 0, split(f.policies), f.out_dir, command_line(line.name, line.args)};
  std::tie(b.fewest, b.most) = object_range(f.objects);
  if (b.names.empty()) throw UsageError("--policies names none");
  for (const auto& p : b.names) policy_from_flag(p);
  // Checks --kind, --mix, --engine and --set first.
  pile_request(f.kind, b.fewest, f.mix, f.planner.seed, f.planner.engine, f.planner.set);
  return b;
}

// Pile i, made and settled, or the error of its last draw.
struct MadePile {
  std::string file_name;  // piles/pile_001.yaml
  int objects = 0;
  std::uint64_t seed = 0;
  std::unique_ptr<PlanRun> run;
  Outcome settled;
  std::string error;
};

MadePile make_pile(const Benchmark& b, int i) {
  MadePile m;
  m.seed = mix_seed(b.f.planner.seed, static_cast<std::uint64_t>(i));
  m.objects = b.fewest + static_cast<int>(m.seed % static_cast<std::uint64_t>(b.most - b.fewest + 1));
  char name[32];
  std::snprintf(name, sizeof name, "pile_%03d.yaml", i + 1);
  m.file_name = std::string("piles/") + name;
  const std::filesystem::path file = b.dir / m.file_name;
  // A draw with no room for its last objects, that the loader refuses, or that does not come
  // to rest in the benchmark's engine is drawn again with the next seed, so that the
  // benchmark has every pile it asks for; the scene's name records the seed that made it.
  for (int draw = 0; draw < kPileDraws; ++draw) {
    try {
      const std::uint64_t pile_seed = draw == 0 ? m.seed : mix_seed(m.seed, static_cast<std::uint64_t>(draw));
      // --set: the piles settle under it too. A carton that slid out of the container's mouth
      // can end reaching out of the workspace: the loader refuses such a pile, unwritten, and
      // it is drawn again.
      write_generated_pile(pile_request(b.f.kind, m.objects, b.f.mix, pile_seed, b.f.planner.engine, b.f.planner.set),
                           file.string(), {}, {});
      m.run = std::make_unique<PlanRun>(file.string(), b.line.vm, b.f.planner);
      m.settled = m.run->settle_root();  // a shelf product balanced on an edge may not rest
      m.error.clear();
      break;
    } catch (const std::exception& e) {  // SceneError, and UsageError from a pile that does not rest
      m.error = e.what();
      m.run.reset();
    }
  }
  return m;
}

// What one finished run prints: a line rewritten in place on a terminal, else one per run.
class Progress {
 public:
  Progress(int piles, int total) : piles_(piles), total_(total), live_(isatty(STDERR_FILENO)) {}
  ~Progress() {
    if (live_) std::fprintf(stderr, "\n");
  }
  void ran(const BenchmarkRun& r) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const int done = ++done_;
    char result[128];
    // A run that could not empty its pile says so: its excess counts only what it took out. One
    // that did not run (a pile that could not be made) has no excess to show.
    const std::string stuck = r.emptied ? "" : ", stuck: " + std::to_string(r.left) + " left";
    if (r.error.empty())
      std::snprintf(result, sizeof result, "excess %7.3f, %d events%s", r.excess, r.events, stuck.c_str());
    else
      std::snprintf(result, sizeof result, "not run");
    char line[256];
    std::snprintf(line, sizeof line, "pile %d/%d (%d objects) %-11s %s  elapsed %s, ≈ %s left", r.pile, piles_,
                  r.objects, r.policy.c_str(), result, minutes(elapsed).c_str(),
                  minutes(elapsed / done * (total_ - done)).c_str());
    if (live_)
      std::fprintf(stderr, "\r%-110s", line);
    else
      std::fprintf(stderr, "%s%s\n", line, r.error.empty() ? "" : ("  (" + r.error + ")").c_str());
  }

 private:
  int piles_, total_, done_ = 0;
  bool live_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

// Every policy not run before on pile i, until a signal stops one (that run is not kept).
void run_pile(const Benchmark& b, int i, const std::set<std::pair<int, std::string>>& done_before,
              std::vector<BenchmarkRun>& runs, Progress& progress) {
  const bool all_done = std::all_of(b.names.begin(), b.names.end(), [&](const std::string& p) {
    return done_before.count({i + 1, p}) > 0;
  });
  if (all_done) return;
  const MadePile m = make_pile(b, i);
  for (const auto& policy : b.names) {
    if (done_before.count({i + 1, policy})) continue;
    if (stop_on_signals()) return;
    BenchmarkRun r;
    if (m.error.empty()) {
      const ExecutionSettings settings =
          execution_settings(*m.run, b.f.noise, b.f.replan, m.seed, b.f.perception_draws);
      std::optional<BenchmarkRun> whole =
          run_policy(*m.run, m.settled, policy, b.f.workers, settings, m.seed, !b.f.no_reuse);
      if (!whole) return;  // a signal: this run is not kept, and --resume runs it again
      r = std::move(*whole);
    } else {
      r.policy = policy;
      r.error = m.error;
    }
    r.pile = i + 1;
    r.scene_file = m.file_name;
    r.objects = m.objects;
    runs.push_back(r);
    write_text_file(b.dir / "runs.csv", benchmark_runs_csv(runs));  // an interrupted benchmark keeps its runs
    progress.ran(r);
  }
}

// Stopped by a signal: the table over the piles every policy finished; runs.csv keeps every
// whole run, and --resume goes on from there.
int stopped(const Benchmark& b, std::vector<BenchmarkRun> runs) {
  runs = complete_piles(b.names, runs);
  std::set<int> finished;
  for (const auto& r : runs) finished.insert(r.pile);
  write_outputs(b.dir, b.command, {{"interrupted", "yes"}, {"piles_finished", std::to_string(finished.size())}},
                b.names, runs);
  std::cerr << "sda benchmark: interrupted after " << finished.size() << " of " << b.f.piles
            << " piles (the table is theirs); go on with:\n  " << b.command << (b.f.resume ? "" : " --resume") << "\n";
  return kExitUnproven;
}

int finished(const Benchmark& b, std::vector<BenchmarkRun> runs) {
  const BenchmarkFlags& f = b.f;
  std::vector<std::pair<std::string, std::string>> recorded = {
      {"piles", std::to_string(f.piles)},
      {"objects", f.objects},
      {"kind", f.kind},
      {"mix", f.mix.empty() ? "default" : f.mix},
      {"policies", f.policies},
      {"perception_noise", f.noise},
      {"perception_draws", std::to_string(f.perception_draws)},
      {"replan", f.replan},
      {"seed", std::to_string(f.planner.seed)},
      {"engine", f.planner.engine},
      {"time_limit_s", std::to_string(f.planner.time_limit)},
      {"virtual_workers", std::to_string(f.planner.virtual_workers)},
      {"gap", std::to_string(f.planner.gap)},
      {"search", f.planner.search},
      {"workers", std::to_string(f.workers)},
      {"reuse", f.no_reuse ? "no" : "yes"},
      {"event_cost", std::to_string(f.planner.event_cost)},
      {"drops", !f.planner.drops.empty()      ? f.planner.drops
                : f.planner.search == "paper" ? "infinite"
                                              : "finite"}};
  // Resumed runs came first: every pile's runs together again, in --policies order.
  const auto rank = [&](const std::string& p) {
    return std::find(b.names.begin(), b.names.end(), p) - b.names.begin();
  };
  std::stable_sort(runs.begin(), runs.end(), [&](const BenchmarkRun& x, const BenchmarkRun& y) {
    return x.pile != y.pile ? x.pile < y.pile : rank(x.policy) < rank(y.policy);
  });
  write_outputs(b.dir, b.command, recorded, b.names, runs);
  return kExitOk;
}

int run_benchmark(const BenchmarkFlags& f, const CommandLine& line) {
  if (!f.compare.empty()) return compare_runs(f.compare, f.out_dir, command_line(line.name, line.args));
  const Benchmark b = checked(f, line);
  if (f.summarise) return summarise_runs(b.dir, b.names, b.command);
  std::filesystem::create_directories(b.dir / "piles");
  std::vector<BenchmarkRun> runs;
  if (f.resume) runs = resumed_runs(b.dir, line.args);
  write_text_file(b.dir / kStartedBy, started_by(line.args));
  std::set<std::pair<int, std::string>> done_before;
  for (const auto& r : runs) done_before.emplace(r.pile, r.policy);
  {
    Progress progress(f.piles, f.piles * static_cast<int>(b.names.size()) - static_cast<int>(runs.size()));
    for (int i = 0; i < f.piles && !stop_on_signals(); ++i) run_pile(b, i, done_before, runs, progress);
  }
  return stop_on_signals() ? stopped(b, std::move(runs)) : finished(b, std::move(runs));
}

void add_benchmark_flags(po::options_description& o, BenchmarkFlags& f) {
  o.add_options()("piles", po::value(&f.piles)->default_value(f.piles), "generated piles")(
      "objects", po::value(&f.objects)->default_value(f.objects), "objects per pile: N, or A-B drawn per pile")(
      "kind", po::value(&f.kind)->default_value(f.kind), "container or shelf")(
      "mix", po::value(&f.mix), "kinds of object, e.g. cartons,cans,boxes (sda scene generate)")(
      "policies", po::value(&f.policies)->default_value(f.policies), "the policies to run, comma-separated")(
      "perception-noise", po::value(&f.noise)->default_value(f.noise), "POS,ROT at every perception (sda execute)")(
      "perception-draws", po::value(&f.perception_draws)->default_value(f.perception_draws), kPerceptionDrawsHelp)(
      "replan", po::value(&f.replan)->default_value(f.replan), "always or never (sda execute)")(
      "no-reuse", po::bool_switch(&f.no_reuse), "sda: no warm start from earlier decisions' outcomes");
  add_workers_flag(o, f.workers, "simulator threads for each policy");
  o.add_options()("out", po::value(&f.out_dir)->default_value(f.out_dir),
                  "directory for table.md, summary.csv, runs.csv, damage.svg, benchmark.json and piles/")(
      "summarise", po::bool_switch(&f.summarise),
      "write the outputs again from OUT/runs.csv alone (of a benchmark stopped early), over "
      "the piles every one of --policies finished")(
      "resume", po::bool_switch(&f.resume),
      "continue a benchmark stopped early: keep OUT/runs.csv's runs and run only the (pile, policy) pairs "
      "it lacks; the other flags must be the ones it was started with")(
      "compare", po::value(&f.compare),
      "DIR (repeatable): one table of several benchmarks of the same piles, into --out; a later DIR's sda "
      "runs are named by the flags it was started with beyond the first DIR's, and paired with the first "
      "DIR's baselines (docs/benchmark.md#variants-side-by-side)");
  add_planner_flags(o, f.planner, false);
}

}  // namespace

int benchmark_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<BenchmarkFlags>();
  f->planner.engine = "mujoco";  // the piles are generated and settled in MuJoCo (sda scene generate)
  f->planner.time_limit = 4;     // [s] per decision: a robot waits seconds, not minutes, for its next move
  Command command{"sda benchmark", "sda benchmark",
                  "every policy closed-loop on the same generated piles: the damage each does"};
  command.notes =
      "\nPile i is generated with seed mix(--seed, i); every policy starts from the same settled pile and\n"
      "the same first perception. --time-limit bounds each of sda's searches. SIGINT or SIGTERM stops it\n"
      "after the step under way, with the table of the piles it finished. Exit codes: 0 done, 2 error,\n"
      "3 stopped by a signal (go on with --resume).\n";
  command.options = [f](po::options_description& o) { add_benchmark_flags(o, *f); };
  command.run = [f](const CommandLine& line) { return run_benchmark(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
