// --engine, shared by sda predict, sda plan, sda experiment, sda-coordinator and sda-worker.
#pragma once

#include <string>

#include "apps/cli/usage_error.h"
#include "common/search/engine_kind.h"

namespace sda::cli {

inline constexpr const char* kEngineHelp =
    "physics engine: simbody (the reference) or mujoco (docs/physics-validation.md); default: the engine the "
    "scene was settled with (its settled_with), else simbody";

// --engine's value, or where it was not given the engine the scene says it was settled with
// (Scene::settled_with), else simbody.
inline std::string engine_or_scenes(const std::string& flag, const std::string& settled_with) {
  if (!flag.empty()) return flag;
  return settled_with.empty() ? "simbody" : settled_with;
}

// The flag's value as an engine. Throws UsageError naming the flag and the engines there are.
inline EngineKind engine_from_flag(const std::string& value) {
  if (const auto engine = parse_engine_kind(value)) return *engine;
  throw UsageError("--engine must be simbody or mujoco, not '" + value + "'");
}

}  // namespace sda::cli
