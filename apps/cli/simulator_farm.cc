#include "apps/cli/simulator_farm.h"

#include "common/search/thread_pool_dispatcher.h"
#include "common/search/virtual_farm_dispatcher.h"

namespace sda::cli {

std::unique_ptr<JobDispatcher> simulator_farm(const Simulator& simulator, int workers, const PlannerFlags& flags,
                                              PlannerSettings& settings) {
  const std::optional<VirtualFarmSettings> virtual_farm = virtual_farm_settings(flags, workers);
  if (!virtual_farm) return std::make_unique<ThreadPoolDispatcher>(simulator, workers);
  auto farm = std::make_unique<VirtualFarmDispatcher>(simulator, *virtual_farm);
  settings.clock = [clock = farm.get()] { return clock->now(); };
  return farm;
}

std::optional<VirtualFarmFigures> virtual_farm_figures(const JobDispatcher& dispatcher) {
  if (const auto* farm = dynamic_cast<const VirtualFarmDispatcher*>(&dispatcher)) return farm->figures();
  return std::nullopt;
}

}  // namespace sda::cli
