// One plan of the whole configuration from the plans of its independent piles
// (worker/simulation/independent_piles.h), each made by a Planner on that pile alone.
//
// The merge rule. A step's cost is a maximum over the passive objects, and an object that does
// not move adds its resting value u: 1 to c_v and c_w, 0 to c_p and c_l (common/costs/costs.h).
// Removing an object of one pile moves nothing in the others, so in the whole scene a step costs
// what it costs in its pile, with one exception: a pile's last object. Its pile plan has nothing
// left (cost 0); in the whole scene the other piles are still there, untouched (cost u), unless
// it is the scene's last object. Every interleaving of the piles' sequences therefore costs
//   Σ_g C_g + (G − 1) · u,
// so the best whole-scene orders are the combinations of the piles' best, and any interleaving
// of one is as good. The merged order takes the lexicographically least interleaving: at each
// step, the smallest next object of any pile (the planner's own tie-break).
#pragma once

#include <vector>

#include "coordinator/search/planner.h"

namespace sda {

// `plans[g]` is the plan of pile g, whose settled objects are `roots[g]`. The merged plan ranks
// the top_k best combinations; its lower bound and gap combine the piles' the same way, its
// status is the weakest pile's, and its statistics add up (the nodes only the decomposition
// covers count as `by_piles`). Its tree hangs each pile's tree below the best sequence of the
// piles before it.
Plan merge_pile_plans(const std::vector<Plan>& plans, const std::vector<Configuration>& roots, CostKind cost,
                      int top_k);

}  // namespace sda
