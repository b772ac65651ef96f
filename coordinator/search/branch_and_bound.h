// The search behind Planner::plan (planner.h): a depth-first branch-and-bound over the lazily
// expanded tree of removal orders (paper Alg. 3–4), with the similarity cache, exact top-K and,
// in mode best, an admissible lower bound and cheapest-first children. It consumes outcomes in
// its own fixed order; its simulations are booked in job_book.h, speculation ahead of it lives
// in speculation.h, and what it met is kept in search_record.h.
#pragma once

#include <vector>

#include "common/search/job.h"
#include "common/search/job_dispatcher.h"
#include "coordinator/search/planner.h"

namespace sda {

// Plans from `root` (the settled configuration of every object to remove) on the dispatcher's
// simulators. Stops as the settings say; the plan says why. The scene gives, with a gap, the
// rule of thumb's order of a node's children (heuristic_orders.h); an empty one, the object order.
Plan branch_and_bound(const Scene& scene, JobDispatcher& dispatcher, const PlannerSettings& settings,
                      const PlannerHooks& hooks, const std::vector<KnownOutcome>& preloaded, const Configuration& root);

}  // namespace sda
