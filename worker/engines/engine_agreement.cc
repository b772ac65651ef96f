#include "worker/engines/engine_agreement.h"

#include <cmath>
#include <cstdio>

namespace sda {

std::string verdict(const EngineResult& r, CostKind cost) {
  const Outcome& o = *r.outcome;
  std::string out = std::string(to_string(r.engine)) + " " + std::string(to_string(o.status));
  if (!has_infinite_cost(o.status)) {
    char value[64];
    std::snprintf(value, sizeof value, ", %s %.4g", std::string(to_string(cost)).c_str(), o.cost(cost));
    out += value;
  } else if (!o.message.empty()) {
    out += " (" + o.message + ")";
  }
  return out;
}

std::string disagreement(const EngineResult& a, const EngineResult& b, CostKind cost, double threshold) {
  const Outcome &x = *a.outcome, &y = *b.outcome;
  if (x.status == OutcomeStatus::exceeds_budget || y.status == OutcomeStatus::exceeds_budget) return "";
  const double cx = x.cost(cost), cy = y.cost(cost);
  const bool both_finite = std::isfinite(cx) && std::isfinite(cy);
  const bool same = both_finite ? (cx > threshold) == (cy > threshold) : std::isinf(cx) && std::isinf(cy);
  return same ? "" : verdict(a, cost) + "; " + verdict(b, cost);
}

}  // namespace sda
