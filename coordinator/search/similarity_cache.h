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

// Values by (configuration, active object), found again for any similar configuration.
template <class Value>
class SimilarityMap {
 public:
  explicit SimilarityMap(SimilarityTolerance tolerance = {}) : tolerance_(tolerance) {}

  // The value stored for a configuration similar to `configuration`, removing `active`.
  const Value* find(const Configuration& configuration, int active) const {
    const auto it = entries_.find({configuration.objects, active});
    if (it == entries_.end()) return nullptr;
    for (const Entry& e : it->second)
      if (similar(e.configuration, configuration, tolerance_)) return &e.value;
    return nullptr;
  }
  // Stores a value, or replaces the one of a similar configuration (which keeps its configuration).
  void store(const Configuration& configuration, int active, const Value& value) {
    auto& list = entries_[{configuration.objects, active}];
    for (Entry& e : list)
      if (similar(e.configuration, configuration, tolerance_)) {
        e.value = value;
        return;
      }
    list.push_back({configuration, value});
    ++size_;
  }
  std::size_t size() const { return size_; }
  void clear() {
    entries_.clear();
    size_ = 0;
  }

 private:
  using Key = std::pair<std::vector<int>, int>;  // objects, active
  struct Entry {
    Configuration configuration;
    Value value;
  };
  SimilarityTolerance tolerance_;
  std::map<Key, std::vector<Entry>> entries_;
  std::size_t size_ = 0;
};

using SimilarityCache = SimilarityMap<Outcome>;

}  // namespace sda
