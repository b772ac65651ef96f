#include "coordinator/search/search_statistics.h"

namespace sda {

std::int64_t full_tree_size(int objects) {
  // n!/i! for i = n down to 1: 1, n, n(n−1), …
  std::int64_t total = 0, level = 1;
  for (int i = objects; i >= 1; --i) {
    if (total > kTreeSizeCap - level) return kTreeSizeCap;
    total += level;
    if (i > 1 && level > kTreeSizeCap / i) return kTreeSizeCap;
    level *= i;
  }
  return total;
}

}  // namespace sda
