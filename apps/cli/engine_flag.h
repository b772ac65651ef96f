// --engine, shared by sda predict, sda plan, sda experiment, sda-coordinator and sda-worker.
#pragma once

#include <string>

#include "apps/cli/usage_error.h"
#include "common/search/engine_kind.h"

namespace sda::cli {

inline constexpr const char* kEngineHelp =
    "physics engine: simbody (the reference) or mujoco (docs/physics-validation.md)";

// The flag's value as an engine. Throws UsageError naming the flag and the engines there are.
inline EngineKind engine_from_flag(const std::string& value) {
  if (const auto engine = parse_engine_kind(value)) return *engine;
  throw UsageError("--engine must be simbody or mujoco, not '" + value + "'");
}

}  // namespace sda::cli
