// A generated pile written as a scene file, shared by `sda scene generate`, `sda benchmark` and
// sdafarm.generate: the request the flags ask for, and the pile written only when it loads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "worker/generator/pile_generator.h"

namespace sda::cli {

// The request the generate flags ask for: --kind, --objects, --mix (cartons, cans, boxes;
// "": the kind's), --seed, --engine, and each --set NAME=VALUE its drops settle under. Throws
// UsageError.
PileRequest pile_request(const std::string& kind, int objects, const std::string& mix, std::uint64_t seed,
                         const std::string& engine, const std::vector<std::string>& set = {});

struct WrittenPile {
  GeneratedPile pile;
  std::string deepest;  // "deepest overlap 0.51 mm: 'a' into object 'b'", or "no two shapes overlap"
};

// Generates the pile and writes it to `output`, unless what would be written does not load
// (checked from `output`'s folder)
// (a SceneError naming the problem, after `refused` hears the deepest overlap); `placed` hears
// each object come to rest (may be empty).
WrittenPile write_generated_pile(const PileRequest& request, const std::string& output,
                                 const std::function<void(int placed)>& placed,
                                 const std::function<void(const std::string& deepest)>& refused);

}  // namespace sda::cli
