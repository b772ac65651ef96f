// The paper's "re-use of similar configurations": outcomes by (configuration, active object),
// found again for any configuration that holds the same objects with every pose within the
// tolerances. Reusing a configuration's outcomes reuses its whole subtree.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "common/search/job.h"

namespace sda {

struct SimilarityTolerance {
  // Defaults: well above the simulator's resting jitter (µm) and settling creep (< 0.4 mm,
  // docs/simulation.md), well below a disturbance that matters (c_w 1.1 on a 0.3 m carton ≈ 3 cm).
  double position = 0.005;  // [m]
  double angle = 0.035;     // [rad] (2°)
};

bool similar(const Configuration& a, const Configuration& b, const SimilarityTolerance& tolerance);

class SimilarityCache {
 public:
  explicit SimilarityCache(SimilarityTolerance tolerance = {}) : tolerance_(tolerance) {}

  // The outcome stored for a configuration similar to `configuration`, removing `active`.
  const Outcome* find(const Configuration& configuration, int active) const;
  // Stores (or replaces, for a similar configuration) an outcome.
  void store(const Configuration& configuration, int active, const Outcome& outcome);
  std::size_t size() const { return size_; }

 private:
  using Key = std::pair<std::vector<int>, int>;  // objects, active
  struct Entry {
    Configuration configuration;
    Outcome outcome;
  };
  SimilarityTolerance tolerance_;
  std::map<Key, std::vector<Entry>> entries_;
  std::size_t size_ = 0;
};

}  // namespace sda
