#include "apps/cli/plan_piles.h"

#include <algorithm>
#include <chrono>

#include "apps/cli/usage_error.h"
#include "coordinator/search/pile_merge.h"
#include "worker/simulation/independent_piles.h"

namespace sda::cli {

Plan plan_by_piles(const PlanRun& run, const Configuration& root, const PileSearch& search_pile,
                   const std::function<Plan()>& search_whole, std::string& note) {
  note.clear();
  if (run.piles && run.settings.horizon > 0)
    throw UsageError("--piles and --depth do not go together: a lookahead's sequences are not whole orders to merge");
  const std::vector<std::vector<int>> piles =
      run.piles ? independent_piles(run.scene, root, run.stack.settings(), LocalitySettings{}.margin)
                : std::vector<std::vector<int>>{};
  if (piles.size() < 2) return search_whole();

  const auto start = std::chrono::steady_clock::now();
  std::vector<Plan> plans;
  std::vector<Configuration> roots;
  for (std::size_t p = 0; p < piles.size(); ++p) {
    Configuration others;
    for (std::size_t q = 0; q < piles.size(); ++q)
      if (q != p) others = merged(others, restricted(root, piles[q]));
    PlannerSettings settings = run.settings;
    settings.time_limit -= std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    settings.time_limit = std::max(settings.time_limit, 0.0);
    roots.push_back(restricted(root, piles[p]));
    std::string breach;
    plans.push_back(search_pile(roots.back(), others, settings, static_cast<int>(p), breach));
    if (!breach.empty()) {
      note = "piles: planned whole, since " + breach + "\n";
      return search_whole();
    }
  }
  Plan plan = merge_pile_plans(plans, roots, run.settings.cost, run.settings.top_k);
  plan.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace sda::cli
