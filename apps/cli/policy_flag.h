// --policy, shared by sda plan, sda execute and sda benchmark.
#pragma once

#include <algorithm>
#include <string>

#include "apps/cli/usage_error.h"
#include "coordinator/policy/policy.h"

namespace sda::cli {

inline constexpr const char* kPolicyHelp =
    "sda (the search; sda-depthN: the search N removals deep, as --depth N), greedy (one step of lookahead), "
    "top-first, front-first or random (seeded by --seed)";

// A --policy value: its kind, and for sda-depthN the lookahead depth N (0: none given).
struct PolicyChoice {
  PolicyKind kind = PolicyKind::sda;
  int depth = 0;
};

inline PolicyChoice policy_from_flag(const std::string& value) {
  if (const auto kind = parse_policy_kind(value)) return {*kind, 0};
  const std::string prefix = "sda-depth";
  if (value.size() > prefix.size() && value.compare(0, prefix.size(), prefix) == 0 &&
      value.size() <= prefix.size() + 3 &&
      std::all_of(value.begin() + static_cast<std::ptrdiff_t>(prefix.size()), value.end(),
                  [](char c) { return c >= '0' && c <= '9'; })) {
    const int depth = std::stoi(value.substr(prefix.size()));
    if (depth >= 1) return {PolicyKind::sda, depth};
  }
  throw UsageError(
      "--policy must be sda, sda-depthN (N from 1 to 999), greedy, top-first, front-first or random, not '" + value +
      "'");
}

// The planner's settings for the chosen policy: sda-depthN sets the lookahead depth.
inline PlannerSettings with_policy_depth(PlannerSettings settings, const PolicyChoice& choice) {
  if (choice.depth > 0) settings.horizon = choice.depth;
  return settings;
}

}  // namespace sda::cli
