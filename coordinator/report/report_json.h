// JSON pieces every report shares (plan report, experiment, sda predict): the versions, the tree
// statistics, grasp attempts. Included only by the report writers' .cc files.
#pragma once

#include <nlohmann/json.hpp>

#include "common/search/job.h"
#include "coordinator/search/search_statistics.h"

namespace sda {

// sdafarm version, git revision, Simbody version, compiler, build type.
nlohmann::ordered_json versions_json();
// Every count of SearchStatistics, by the paper's names.
nlohmann::ordered_json statistics_json(const SearchStatistics& s);
// The grasp candidates an outcome gave up before its own: grasp, status, message, wall_time.
nlohmann::ordered_json attempts_json(const Outcome& o);

}  // namespace sda
