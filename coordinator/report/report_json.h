// JSON pieces every report shares (plan report, experiment): the versions and the tree statistics.
// Included only by the report writers' .cc files.
#pragma once

#include <nlohmann/json.hpp>

#include "coordinator/search/search_statistics.h"

namespace sda {

// sdafarm version, git revision, Simbody version, compiler, build type.
nlohmann::ordered_json versions_json();
// Every count of SearchStatistics, by the paper's names.
nlohmann::ordered_json statistics_json(const SearchStatistics& s);

}  // namespace sda
