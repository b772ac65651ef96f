// Whether a path names something inside the folder it is relative to: what a file name that came
// from elsewhere (a farm's scene bundle) may be.
#pragma once

#include <filesystem>

namespace sda {

// Relative, without a root, and with no ".." part.
inline bool stays_inside(const std::filesystem::path& p) {
  if (p.empty() || p.is_absolute() || p.has_root_name()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return true;
}

}  // namespace sda
