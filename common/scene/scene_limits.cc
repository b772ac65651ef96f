#include "common/scene/scene_limits.h"

#include <sstream>

namespace sda {

std::string describe(const Range& range) {
  std::ostringstream out;
  out << "[" << range.min << ", " << range.max << "]" << (*range.unit ? " " : "") << range.unit;
  return out.str();
}

}  // namespace sda
