// sda plan SCENE: the gentlest removal order, on an embedded farm of simulator threads.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli/command.h"
#include "apps/cli/plan_run.h"
#include "apps/cli/planner_flags.h"
#include "apps/cli/policy_flag.h"
#include "apps/cli/policy_plan.h"
#include "apps/cli/workers_flag.h"
#include "apps/sda/commands.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

// "12.3 s", "4 min 05 s"
std::string duration(double seconds) {
  char buf[32];
  if (seconds < 90)
    std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  else
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(seconds / 60), static_cast<int>(seconds) % 60);
  return buf;
}

// One line on a terminal, rewritten in place: how far the search is.
void show_progress(const PlanProgress& p) {
  const double done = p.full_tree > 0 ? static_cast<double>(p.simulated + p.pruned + 1) / p.full_tree : 0;
  const std::string best = std::isfinite(p.best_cost) ? std::to_string(p.best_cost).substr(0, 6) : "-";
  const std::string estimate = done > 0.02 ? duration(p.elapsed * (1 - done) / done) : "?";
  const std::string gap = std::isfinite(p.best_cost) && p.best_cost > 0
                              ? std::to_string(100 * (p.best_cost - p.lower_bound) / p.best_cost).substr(0, 5) + "%"
                              : "-";
  std::fprintf(
      stderr,
      "\r  simulated %lld  pruned %lld  in flight %lld  best %s  gap %s  elapsed %s  tree %.0f%% (≤ %s left)   ",
      static_cast<long long>(p.simulated), static_cast<long long>(p.pruned), static_cast<long long>(p.in_flight),
      best.c_str(), gap.c_str(), duration(p.elapsed).c_str(), 100 * done, estimate.c_str());
}

// A baseline's removal order: the policy's choice at every configuration the simulation leaves.
int print_policy_plan(const PlanRun& run, PolicyKind kind, const Outcome& settled, int workers,
                      const std::string& command, const PlanOutputs& outputs) {
  const PolicyPlan p = plan_with_policy(run, kind, settled, workers);
  const Rollout& rollout = p.rollout;
  const std::string title = std::string(to_string(kind)) + " sequence";
  if (rollout.complete)
    print_sequence(run.scene, run.settings, rollout.sequence, title.c_str(), std::cout);
  else
    std::cout << to_string(kind) << ": no complete order, after " << rollout.sequence.steps.size()
              << " removals: " << rollout.stopped << "\n";
  std::printf("policy %s: %lld simulations, deciding %.1f s, wall time %.1f s\n", std::string(to_string(kind)).c_str(),
              static_cast<long long>(rollout.simulations), rollout.planning_time, p.plan.wall_time);
  ReportContext context = run.report_context(command, workers, settled);
  context.policy = std::string(to_string(kind));
  write_plan_files(run, p.plan, context, outputs, std::cout);
  return rollout.complete ? kExitOk : kExitNo;
}

struct PlanFlags {
  int workers = 1;
  std::string report, html, policy = "sda";
  bool quiet = false;
  PlannerFlags planner;
};

void say_what_is_planned(const PlanRun& run, const PlanFlags& f) {
  std::cerr << "planning " << run.scene.name << ": " << run.scene.objects.size() << " objects, search "
            << f.planner.search << ", " << to_string(run.settings.cost) << ", " << f.workers << " simulator"
            << (f.workers > 1 ? "s" : "") << "\n";
  if (run.settings.horizon > 0)
    std::cerr << "lookahead " << run.settings.horizon << " removals deep: a sequence is its first "
              << run.settings.horizon << " removals, the rest priced at the bound\n";
}

int run_plan(const PlanFlags& f, const CommandLine& line) {
  check_workers(f.workers);
  PlanRun run(line.vm["scene"].as<std::string>(), line.vm, f.planner);
  if (!f.html.empty()) run.settings.record_trajectories = true;
  run.settings.interrupt = &stop_on_signals();
  const Outcome settled = run.settle_root();
  const std::string command = command_line(line.name, line.args);
  const PolicyChoice choice = policy_from_flag(f.policy);
  if (choice.kind != PolicyKind::sda)
    return print_policy_plan(run, choice.kind, settled, f.workers, command, {f.report, f.html});
  run.settings = with_policy_depth(run.settings, choice);
  const bool live = !f.quiet && isatty(STDERR_FILENO);
  if (!f.quiet) say_what_is_planned(run, f);
  std::string piles_note;
  const Plan plan = plan_root(run, settled.child, f.workers, live ? show_progress : nullptr, piles_note);
  if (live) std::fprintf(stderr, "\n");
  const ReportContext context = run.report_context(command, f.workers, settled);
  write_plan_outputs(run, plan, context, {f.report, f.html}, std::cout);
  std::cout << run.locality_summary() << run.engines_summary(context) << piles_note;
  return plan_exit_code(plan);
}

}  // namespace

int plan_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<PlanFlags>();
  Command command{"sda plan", "sda plan SCENE", "the removal order that disturbs the other objects least", "scene"};
  command.notes =
      "\nexit codes: 0 a plan was found (optimal, or within --gap), 1 every removal order has an infinite-cost\n"
      "step, 2 error, 3 stopped by --time-limit or a signal (the best so far, with its proven gap)\n";
  command.options = [f](po::options_description& o) {
    add_workers_flag(o, f->workers);
    o.add_options()("report", po::value(&f->report), "write the full JSON report to this file")(
        "html", po::value(&f->html),
        "write the plan as a self-contained page (as sda view); implies --record-trajectories")(
        "quiet", po::bool_switch(&f->quiet), "no header and no progress line on stderr")(
        "policy", po::value(&f->policy)->default_value(f->policy),
        "sda: the search; greedy, top-first, front-first, random: a baseline's order, "
        "each choice simulated (docs/benchmark.md#policies)");
    add_planner_flags(o, f->planner);
  };
  command.run = [f](const CommandLine& line) { return run_plan(*f, line); };
  return run_command(command, args);
}

}  // namespace sda::cli
