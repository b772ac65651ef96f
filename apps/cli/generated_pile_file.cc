#include "apps/cli/generated_pile_file.h"

#include <filesystem>
#include <sstream>

#include "apps/cli/engine_flag.h"
#include "apps/cli/usage_error.h"
#include "common/scene/scene_checks.h"
#include "common/scene/scene_error.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_writer.h"
#include "common/util/text_file.h"

namespace sda::cli {
namespace {

std::vector<Product> parse_mix(const std::string& text) {
  std::vector<Product> mix;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto product = parse_product(item);
    if (!product) throw UsageError("--mix: unknown kind '" + item + "' (cartons, cans, boxes)");
    mix.push_back(*product);
  }
  if (mix.empty()) throw UsageError("--mix needs at least one of cartons, cans, boxes");
  return mix;
}

}  // namespace

PileRequest pile_request(const std::string& kind, int objects, const std::string& mix, std::uint64_t seed,
                         const std::string& engine, const std::vector<std::string>& set) {
  PileRequest r;
  if (kind == "container")
    r.kind = PileKind::container;
  else if (kind == "shelf")
    r.kind = PileKind::shelf;
  else
    throw UsageError("--kind must be container or shelf, not '" + kind + "'");
  if (objects < 1 || objects > 40) throw UsageError("--objects must be in 1..40");
  r.objects = objects;
  if (!mix.empty()) r.mix = parse_mix(mix);
  r.seed = seed;
  r.engine = engine_from_flag(engine);
  for (const std::string& assignment : set) try {
      apply_setting(r.settings, assignment);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  return r;
}

WrittenPile write_generated_pile(const PileRequest& request, const std::string& output,
                                 const std::function<void(int placed)>& placed,
                                 const std::function<void(const std::string& deepest)>& refused) {
  WrittenPile w{generate_pile(request, placed), ""};
  const std::string yaml = scene_yaml(w.pile.scene);
  // How far the settled contacts sank: a scene may start 2 mm deep at most (scene_checks.h).
  const DeepestOverlap deepest = deepest_overlap(w.pile.scene);
  w.deepest = deepest.depth > 0 ? "deepest overlap " + std::to_string(1000 * deepest.depth).substr(0, 5) + " mm: '" +
                                      deepest.object + "' into " + deepest.other
                                : "no two shapes overlap";
  try {
    // What is written must load, from where it goes: a SceneError names the problem.
    parse_scene(yaml, output, std::filesystem::path(output).parent_path());
  } catch (const SceneError&) {
    if (refused) refused(w.deepest);
    throw;
  }
  write_text_file(output, yaml);
  return w;
}

}  // namespace sda::cli
