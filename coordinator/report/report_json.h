// JSON pieces every report shares (plan report, experiment, sda predict): the versions, the tree
// statistics, grasp attempts. Included only by the report writers' .cc files.
#pragma once

#include <nlohmann/json.hpp>

#include "common/scene/scene.h"
#include "common/search/job.h"
#include "coordinator/search/search_statistics.h"

namespace sda {

// sdafarm version, git revision, Simbody version, compiler, build type.
nlohmann::ordered_json versions_json();
// Every count of SearchStatistics, by the paper's names.
nlohmann::ordered_json statistics_json(const SearchStatistics& s);
// The grasp candidates an outcome gave up before its own: grasp, status, message, wall_time.
nlohmann::ordered_json attempts_json(const Outcome& o);
// The objects an outcome let fall out of the workspace (finite drops): object, fall_height, cost.
nlohmann::ordered_json dropped_json(const Scene& scene, const Outcome& o);

// One removal judged (sda predict --json): what was removed from which scene, the outcome, the
// cost judged by and its threshold. Strings are escaped by the library; infinities are null.
struct JudgedRemoval {
  std::string scene, active;
  const Outcome& outcome;
  CostKind cost;
  double threshold;
  bool accepted;
  double settle_wall_time;  // [s] settling the perceived scene first
};
nlohmann::ordered_json judged_removal_json(const JudgedRemoval& r);

}  // namespace sda
