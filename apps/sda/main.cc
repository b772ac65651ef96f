// sda: plan the order in which to take objects out of a pile so that the rest is disturbed least.
#include <iostream>
#include <string>
#include <vector>

#include "apps/sda/commands.h"

namespace {

using Run = int (*)(const std::vector<std::string>&);

// Every subcommand: its words after `sda`, what to type, and what it does.
struct Subcommand {
  std::vector<std::string> words;
  Run run;
  const char* usage;
  const char* summary;
};

const std::vector<Subcommand>& subcommands() {
  using namespace sda::cli;
  static const std::vector<Subcommand> all = {
      {{"plan"}, plan_command, "plan SCENE", "the removal order that disturbs the other objects least"},
      {{"scene", "check"},
       scene_check_command,
       "scene check FILE...",
       "validate scene files and print a summary of each"},
      {{"scene", "generate"},
       scene_generate_command,
       "scene generate -o FILE --kind container|shelf --objects N --seed S",
       "a messy pile of realistic objects, dropped and settled"},
      {{"scene", "settle"},
       scene_settle_command,
       "scene settle FILE -o OUT",
       "a hand-made scene with every object where it comes to rest"},
      {{"scene", "export"},
       scene_export_command,
       "scene export SCENE --mjcf -o OUT",
       "the scene as MuJoCo reads it, for MuJoCo's own viewer"},
      {{"scene", "import"},
       scene_import_command,
       "scene import FILE.sdf|FILE.urdf -o OUT",
       "a scene from an SDFormat world or a URDF file"},
      {{"predict"},
       predict_command,
       "predict SCENE --active NAME",
       "simulate removing one object; print its costs and verdict"},
      {{"compare-engines"},
       compare_engines_command,
       "compare-engines SCENE...",
       "every first removal in Simbody and in MuJoCo, side by side"},
      {{"execute"},
       execute_command,
       "execute SCENE --policy P --perception-noise POS,ROT",
       "run a policy closed-loop in a world simulation: the damage it does"},
      {{"serve"},
       serve_command,
       "serve [--lcm-url URL] [--workers N]",
       "plan on request: a service on the LCM bus for a robot (docs/service.md)"},
      {{"request"}, request_command, "request SCENE", "ask a running sda serve what to remove next"},
      {{"benchmark"},
       benchmark_command,
       "benchmark --piles N --objects A-B --policies ...",
       "every policy closed-loop on the same generated piles: docs/benchmark.md"},
      {{"experiment"},
       experiment_command,
       "experiment SCENE... --pose-noise POS,ROT",
       "plan each scene many times from noisy perceptions: Table I, Fig. 4"},
      {{"view"},
       view_command,
       "view REPORT -o plan.html",
       "the plan as a page: the scene in 3-D, each step replayed, the tree"},
      {{"tree"}, tree_command, "tree REPORT", "the search tree as Graphviz DOT"},
      {{"replay"}, replay_command, "replay LOG", "the plan and timeline of a farm run, from its lcm-logger log"},
      {{"farm", "keygen"},
       farm_keygen_command,
       "farm keygen -o FILE",
       "a key for an authenticated farm (sda-coordinator, sda-worker --farm-key)"},
      {{"farm", "status"},
       farm_status_command,
       "farm status",
       "the coordinators, workers and message rates of a running farm"},
  };
  return all;
}

// The subcommands whose first word is `group` ("" for all), one or two lines each.
void print_usage(std::ostream& out, const std::string& group) {
  out << "usage: sda COMMAND [ARGS...]\n\ncommands:\n";
  for (const Subcommand& c : subcommands()) {
    if (!group.empty() && c.words.front() != group) continue;
    const std::string usage = c.usage;
    if (usage.size() < 22)
      out << "  " << usage << std::string(22 - usage.size(), ' ') << c.summary << "\n";
    else
      out << "  " << usage << "\n" << std::string(24, ' ') << c.summary << "\n";
  }
  out << "\nRun `sda COMMAND --help` for a command's options.\n";
}

bool starts_with(const std::vector<std::string>& args, const std::vector<std::string>& words) {
  if (args.size() < words.size()) return false;
  for (std::size_t i = 0; i < words.size(); ++i)
    if (args[i] != words[i]) return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    print_usage(std::cout, "");
    return args.empty() ? sda::cli::kExitError : sda::cli::kExitOk;
  }
  for (const Subcommand& c : subcommands())
    if (starts_with(args, c.words))
      return c.run({args.begin() + static_cast<std::ptrdiff_t>(c.words.size()), args.end()});
  // A group's name alone, or with a word it does not have: its commands.
  bool group = false;
  for (const Subcommand& c : subcommands()) group |= c.words.size() > 1 && c.words.front() == args[0];
  if (group) {
    const bool help = args.size() > 1 && (args[1] == "--help" || args[1] == "-h");
    if (!help)
      std::cerr << "sda " << args[0] << ": expected one of its commands"
                << (args.size() > 1 ? ", not '" + args[1] + "'" : std::string()) << "\n\n";
    print_usage(help ? std::cout : std::cerr, args[0]);
    return help ? sda::cli::kExitOk : sda::cli::kExitError;
  }
  std::cerr << "sda: unknown command '" << args[0] << "'\n\n";
  print_usage(std::cerr, "");
  return sda::cli::kExitError;
}
