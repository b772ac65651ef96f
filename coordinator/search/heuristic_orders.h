// Removal orders from the perceived poses alone, without simulating: the baseline policies' rules
// of thumb, and the order in which the search asks for a node's children when a gap lets it
// go down before it knows them all (branch_and_bound.cc).
#pragma once

#include <vector>

#include "common/scene/scene.h"
#include "common/search/job.h"

namespace sda {

// Objects ordered by their highest point, highest first; ties by object index.
std::vector<int> top_first_order(const Scene& scene, const Configuration& perceived);
// The front row first (faces within kFrontRow of the frontmost along the access direction),
// highest first within a row; then the next row.
std::vector<int> front_first_order(const Scene& scene, const Configuration& perceived);
inline constexpr double kFrontRow = 0.05;  // [m]
// A shuffle seeded by `seed` and the configuration (the same perception, the same order).
std::vector<int> random_order(const Configuration& perceived, std::uint64_t seed);

}  // namespace sda
