// --policy, shared by sda plan, sda execute and sda benchmark.
#pragma once

#include <string>

#include "apps/cli/usage_error.h"
#include "coordinator/policy/policy.h"

namespace sda::cli {

inline constexpr const char* kPolicyHelp =
    "sda (the search), greedy (one step of lookahead), top-first, front-first or random (seeded by --seed)";

inline PolicyKind policy_from_flag(const std::string& value) {
  if (const auto kind = parse_policy_kind(value)) return *kind;
  throw UsageError("--policy must be sda, greedy, top-first, front-first or random, not '" + value + "'");
}

}  // namespace sda::cli
