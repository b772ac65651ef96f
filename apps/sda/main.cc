// sda: plan the order in which to take objects out of a pile so that the rest is disturbed least.
#include <iostream>
#include <string>
#include <vector>

#include "apps/sda/commands.h"

namespace {

constexpr const char* kUsage = R"(usage: sda COMMAND [ARGS...]

commands:
  plan SCENE            the removal order that disturbs the other objects least
  scene check FILE...   validate scene files and print a summary of each
  scene generate -o FILE --kind container|shelf --objects N --seed S
                        a messy pile of realistic objects, dropped and settled
  scene settle FILE -o OUT
                        a hand-made scene with every object where it comes to rest
  predict SCENE --active NAME
                        simulate removing one object; print its costs and verdict
  compare-engines SCENE...
                        every first removal in Simbody and in MuJoCo, side by side
  execute SCENE --policy P --perception-noise POS,ROT
                        run a policy closed-loop in a world simulation: the damage it does
  benchmark --piles N --objects A-B --policies ...
                        every policy closed-loop on the same generated piles: docs/benchmark.md
  experiment SCENE... --pose-noise POS,ROT
                        plan each scene many times from noisy perceptions: Table I, Fig. 4
  view REPORT -o plan.html
                        the plan as a page: the scene in 3-D, each step replayed, the tree
  tree REPORT           the search tree as Graphviz DOT
  replay LOG            the plan and timeline of a farm run, from its lcm-logger log
  farm keygen -o FILE   a key for an authenticated farm (sda-coordinator, sda-worker --farm-key)
  farm status           the coordinators, workers and message rates of a running farm

Run `sda COMMAND --help` for a command's options.
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? sda::cli::kExitError : sda::cli::kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "scene") return sda::cli::scene_command(rest);
  if (args[0] == "predict") return sda::cli::predict_command(rest);
  if (args[0] == "compare-engines") return sda::cli::compare_engines_command(rest);
  if (args[0] == "plan") return sda::cli::plan_command(rest);
  if (args[0] == "execute") return sda::cli::execute_command(rest);
  if (args[0] == "benchmark") return sda::cli::benchmark_command(rest);
  if (args[0] == "experiment") return sda::cli::experiment_command(rest);
  if (args[0] == "view") return sda::cli::view_command(rest);
  if (args[0] == "tree") return sda::cli::tree_command(rest);
  if (args[0] == "replay") return sda::cli::replay_command(rest);
  if (args[0] == "farm") return sda::cli::farm_command(rest);
  std::cerr << "sda: unknown command '" << args[0] << "'\n\n" << kUsage;
  return sda::cli::kExitError;
}
