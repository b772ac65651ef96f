// sda scene generate: a messy pile of realistic objects, dropped and settled, as a scene file;
// sda scene settle: a hand-made scene with its objects where they come to rest.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/cli/command.h"
#include "apps/cli/engine_flag.h"
#include "apps/cli/generated_pile_file.h"
#include "apps/cli/usage_error.h"
#include "apps/sda/commands.h"
#include "common/scene/scene_checks.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/search/perceived_configuration.h"
#include "common/util/text_file.h"
#include "worker/engines/engines.h"
#include "worker/generator/pile_generator.h"

namespace po = boost::program_options;

namespace sda::cli {
namespace {

struct GenerateFlags {
  // MuJoCo by default: Simbody's mesh contact lets tumbled cartons' edges sink into each other
  // (40 mm at --seed 1), and leaning piles creep there instead of resting (docs/benchmark.md).
  std::string kind = "container", mix, output, engine = "mujoco";
  int objects = 8;
  std::uint64_t seed = 0;
  std::vector<std::string> set;  // --set NAME=VALUE: simulation settings
};

int generate(const GenerateFlags& f) {
  if (f.output.empty()) throw UsageError("expected -o FILE");
  const PileRequest request = pile_request(f.kind, f.objects, f.mix, f.seed, f.engine, f.set);
  const auto start = std::chrono::steady_clock::now();
  const WrittenPile written = write_generated_pile(
      request, f.output,
      [&](int placed) { std::fprintf(stderr, "\r  %d of %d objects at rest", placed, request.objects); },
      [&](const std::string& deepest) {
        std::cerr << "\nthe pile settled in " << to_string(request.engine) << " does not load, nothing written ("
                  << deepest << "):\n";
      });
  std::fprintf(stderr, "\n");
  const GeneratedPile& pile = written.pile;
  std::printf("%s: %s, %zu objects, %d leaning, %d tipped, %d stacked, %d drops redrawn, %.1f s\n", f.output.c_str(),
              pile.scene.name.c_str(), pile.scene.objects.size(), pile.shape.leaning, pile.shape.tipped,
              pile.shape.stacked, pile.shape.redrawn,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::printf("  %s\n", written.deepest.c_str());
  return kExitOk;
}

int settle(const std::string& file, const std::string& output, const std::string& engine,
           const std::vector<std::string>& set) {
  if (output.empty()) throw UsageError("expected `sda scene settle FILE -o OUT`");
  Scene scene = load_scene(file);
  SimulationSettings usual;  // the scene's settled_settings, then --set
  try {
    usual = settings_for(scene, set);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  // Roughly placed objects may slide or tip far before they rest: only the result must rest
  // under the usual settings, as every scene a plan starts from.
  SimulationSettings far = usual;
  far.unstable_distance = 100;
  far.max_settle_time = 6;
  const EngineKind kind = engine_from_flag(engine);
  const Outcome settled = make_simulator(kind, scene, far)->settle(perceived_configuration(scene));
  Outcome again = settled;
  if (settled.status == OutcomeStatus::ok) again = make_simulator(kind, scene, usual)->settle(settled.child);
  if (again.status != OutcomeStatus::ok) {
    std::cerr << scene.source << " does not come to rest: " << again.message << "\n";
    return kExitNo;
  }
  double most = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    most = std::max(most, (settled.child.poses[i].position - scene.objects[i].pose.position).norm());
    scene.objects[i].pose = settled.child.poses[i];
  }
  scene.settled_with = std::string(to_string(kind));
  scene.settled_settings = changed_settings(usual);
  const std::filesystem::path written_to = std::filesystem::path(output).parent_path();
  rebase_mesh_files(scene, std::filesystem::path(scene.source).parent_path(), written_to);
  const std::string yaml = scene_yaml(scene);
  parse_scene(yaml, output, written_to);  // what is written must load, its meshes from where it goes
  write_text_file(output, yaml);
  std::printf("%s: %zu objects at rest, the furthest moved %.1f mm\n", output.c_str(), scene.objects.size(),
              1000 * most);
  return kExitOk;
}

}  // namespace

int scene_generate_command(const std::vector<std::string>& args) {
  auto f = std::make_shared<GenerateFlags>();
  Command command{"sda scene generate", "sda scene generate -o FILE",
                  "a messy pile: realistic objects dropped at random poses, each drop settled"};
  command.notes = "\nexit codes: 0 written, 2 error\n";
  command.options = [f](po::options_description& o) {
    o.add_options()("kind", po::value(&f->kind)->default_value(f->kind),
                    "container (cartons on a floor, walls behind and beside) or shelf (two boards)")(
        "objects", po::value(&f->objects)->default_value(f->objects), "how many objects, 1..40")(
        "mix", po::value(&f->mix), "kinds drawn from, e.g. cartons,cans,boxes (default: cartons; shelf: cans,boxes)")(
        "seed", po::value(&f->seed)->default_value(0), "the same seed gives the same file")(
        "engine", po::value(&f->engine)->default_value(f->engine), kEngineHelp)(
        "set", po::value(&f->set)->composing(),
        "NAME=VALUE, repeatable: a simulation setting by its report name, e.g. point_contact=0 for Simbody's "
        "own contact (docs/physics-validation.md#mending-simbodys-contact)")("output,o", po::value(&f->output),
                                                                             "the scene file to write");
  };
  command.run = [f](const CommandLine&) { return generate(*f); };
  return run_command(command, args);
}

int scene_settle_command(const std::vector<std::string>& args) {
  auto output = std::make_shared<std::string>();
  auto engine = std::make_shared<std::string>("mujoco");
  auto set = std::make_shared<std::vector<std::string>>();
  Command command{"sda scene settle", "sda scene settle FILE -o OUT",
                  "the scene with every object where it comes to rest", "scene"};
  command.notes =
      "\nFor hand-made scenes: objects placed roughly come to rest leaning on each other.\n"
      "exit codes: 0 written, 1 it does not come to rest, 2 error\n";
  command.options = [output, engine, set](po::options_description& o) {
    o.add_options()("engine", po::value(engine.get())->default_value(*engine), kEngineHelp)(
        "output,o", po::value(output.get()), "the scene file to write")(
        "set", po::value(set.get())->composing(),
        "NAME=VALUE: a simulation setting to settle under, recorded as the scene's settled_settings");
  };
  command.run = [output, engine, set](const CommandLine& line) {
    return settle(line.vm["scene"].as<std::string>(), *output, *engine, *set);
  };
  return run_command(command, args);
}

}  // namespace sda::cli
