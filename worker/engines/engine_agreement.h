// Whether two engines agree on one removal: what `sda compare-engines` prints and what
// `sda plan --engine both` flags. They agree when both fail or both succeed, and when both
// costs are on the same side of the plan's threshold (significant movement, paper §V). Where
// they disagree on whether a removal drops something, the removal is physically uncertain.
#pragma once

#include <string>

#include "common/costs/cost_kind.h"
#include "common/search/engine_kind.h"
#include "common/search/job.h"

namespace sda {

struct EngineResult {
  EngineKind engine = EngineKind::simbody;
  const Outcome* outcome = nullptr;
};

// "" when they agree, or when either stopped at its budget (its cost is then only a bound);
// otherwise both verdicts: "simbody ok, weighted_swept_volume 1.02; mujoco out_of_workspace ('can' left …)".
std::string disagreement(const EngineResult& a, const EngineResult& b, CostKind cost, double threshold);

// One engine's verdict on a removal, as disagreement() words it.
std::string verdict(const EngineResult& result, CostKind cost);

}  // namespace sda
