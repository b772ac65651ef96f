// `--piles`: a plan made of independent piles, each planned alone with the other piles as its
// context and certified, then merged (docs/search.md#independent-piles---piles). The same for
// every planner: `sda plan` searches a pile on its simulator threads, `sda-coordinator` on the
// farm, each pile's jobs carrying the other piles as their context.
#pragma once

#include <functional>
#include <string>

#include "apps/cli/plan_run.h"

namespace sda::cli {

// Searches one pile: `root` its objects, `others` the other piles at rest, `settings` with the
// time left, `pile` its number from 0. Sets `breach` to why the pile's certificate failed (the
// piles are then not independent), or leaves it empty.
using PileSearch = std::function<Plan(const Configuration& root, const Configuration& others,
                                      const PlannerSettings& settings, int pile, std::string& breach)>;

// With --piles and more than one independent pile of `root`, each pile by `search_pile`, the
// plans merged (Plan::piles says so); otherwise, or once a pile's certificate fails,
// `search_whole`, and `note` says why.
Plan plan_by_piles(const PlanRun& run, const Configuration& root, const PileSearch& search_pile,
                   const std::function<Plan()>& search_whole, std::string& note);

}  // namespace sda::cli
