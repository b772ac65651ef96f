// The physics engines a simulation can run on, by name: what reports, jobs and heartbeats carry.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace sda {

// Simbody is the default and the reference (docs/physics-validation.md compares the two).
enum class EngineKind { simbody, mujoco };

inline constexpr std::array<EngineKind, 2> kAllEngineKinds{EngineKind::simbody, EngineKind::mujoco};

std::string_view to_string(EngineKind engine);
std::optional<EngineKind> parse_engine_kind(std::string_view name);

}  // namespace sda
