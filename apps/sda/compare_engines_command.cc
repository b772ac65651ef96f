// sda compare-engines SCENE...: every first-level removal in Simbody and in MuJoCo, from the
// same settled configuration, side by side, with whether they agree (engine_agreement.h).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli/command.h"
#include "apps/cli/plan_run.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_loader.h"
#include "worker/engines/both_engines.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

// "ok 1.0004", "out_of_workspace", "exceeds_budget": one engine's cell of the table.
std::string cell(const Outcome& o, CostKind cost) {
  if (has_infinite_cost(o.status)) return std::string(to_string(o.status));
  char value[48];
  std::snprintf(value, sizeof value, "%s %.4f", std::string(to_string(o.status)).c_str(), o.cost(cost));
  return value;
}

struct SceneAgreement {
  int removals = 0, agreed = 0;
};

SceneAgreement compare_scene(const std::string& file, const std::vector<std::string>& set, std::ostream& out) {
  const Scene scene = load_scene(file);
  const CostKind cost = scene.planner.cost;
  const double threshold = scene.planner.threshold;
  const BothEnginesSimulator both(scene, simulation_settings(scene, set), threshold);
  // One input for both: the perceived poses settled by the reference engine.
  const Outcome settled = settle_perceived(both, scene, "simbody");  // the reference settles
  char line[512];
  out << file << ": " << scene.objects.size() << " objects, " << to_string(cost) << ", threshold " << threshold
      << ", settled by simbody\n";
  std::snprintf(line, sizeof line, "  %-20s %-28s %-28s %s\n", "removing", "simbody", "mujoco", "verdict");
  out << line;
  SceneAgreement a;
  double wall[2] = {0, 0};
  for (int object : settled.child.objects) {
    Job job;
    job.configuration = settled.child;
    job.active = object;
    job.cost = cost;
    job.weights = scene.planner.weights;
    const BothOutcomes r = both.simulate_each(job);
    const Outcome &s = r.simbody, &m = r.mujoco;
    const std::string& differ = r.disagreement;
    wall[0] += s.stats.wall_time;
    wall[1] += m.stats.wall_time;
    ++a.removals;
    if (differ.empty()) ++a.agreed;
    std::snprintf(line, sizeof line, "  %-20s %-28s %-28s %s\n", scene.objects[object].name.c_str(),
                  cell(s, cost).c_str(), cell(m, cost).c_str(), differ.empty() ? "agree" : "DISAGREE");
    out << line;
  }
  std::snprintf(line, sizeof line,
                "  agree on %d of %d removals; simulation wall time %.2f s simbody, %.2f s mujoco (%.1fx)\n\n",
                a.agreed, a.removals, wall[0], wall[1], wall[1] > 0 ? wall[0] / wall[1] : 0.0);
  out << line;
  return a;
}

}  // namespace

int compare_engines_command(const std::vector<std::string>& args) {
  Command command{"sda compare-engines", "sda compare-engines SCENE...",
                  "every first removal in Simbody and in MuJoCo, side by side", "scene"};
  command.max_positional = -1;
  command.missing = "expected one or more SCENE files";
  command.notes =
      "\nTwo engines agree on a removal when both fail or both succeed, and both costs lie on the same "
      "side of the scene's threshold.\nexit codes: 0 they agree on every removal, 1 not, 2 error\n";
  auto set = std::make_shared<std::vector<std::string>>();
  command.options = [set](po::options_description& o) {
    o.add_options()("set", po::value(set.get())->composing(),
                    "NAME=VALUE: a simulation setting for both engines (default: each scene's settled_settings)");
  };
  command.run = [set](const CommandLine& line) {
    SceneAgreement all;
    for (const auto& file : line.vm["scene"].as<std::vector<std::string>>()) {
      const SceneAgreement a = compare_scene(file, *set, std::cout);
      all.removals += a.removals;
      all.agreed += a.agreed;
    }
    std::cout << "verdict: the engines agree on " << all.agreed << " of " << all.removals << " removals\n";
    return all.agreed == all.removals ? kExitOk : kExitNo;
  };
  return run_command(command, args);
}

}  // namespace sda::cli
