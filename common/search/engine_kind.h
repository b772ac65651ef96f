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

// What a plan is simulated on: one engine, or both (every removal on each, the worse cost
// counts; sda plan only). Jobs of `both` run on Simbody, each also on MuJoCo.
enum class EngineChoice { simbody, mujoco, both };

std::string_view to_string(EngineChoice choice);
std::optional<EngineChoice> parse_engine_choice(std::string_view name);  // "simbody", "mujoco", "both"
EngineKind jobs_engine(EngineChoice choice);                             // the engine the plan's jobs name
EngineChoice engine_choice_of(EngineKind engine);                        // that engine alone

}  // namespace sda
