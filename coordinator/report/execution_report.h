// What sda execute reports: each step's realised costs and events, as a table and as JSON.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/scene/scene.h"
#include "coordinator/execute/closed_loop.h"

namespace sda {

void print_execution(const Scene& scene, const Execution& run, std::ostream& out);
// `recorded`: the command, policy, noise, seed and every setting that produced it.
std::string execution_json(const Scene& scene, const Execution& run,
                           const std::vector<std::pair<std::string, std::string>>& recorded);
// "carton1, can3" or "-"
std::string object_names(const Scene& scene, const std::vector<int>& objects);

}  // namespace sda
