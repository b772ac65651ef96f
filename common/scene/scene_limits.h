// The ranges a scene's values must lie in (docs/scene-format.md, "Limits"). Far beyond what a
// container or a shelf holds, and tight enough that nothing downstream overflows or runs for
// ever: a convex hull wider than 64 m overflows its exact arithmetic, an edge of 1e155 corrupts
// SimTK's bounding boxes, a gripper at 1 µm/s never finishes its path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace sda {

struct Range {
  double min, max;  // inclusive
  const char* unit;
};

// "[0.02, 5] m/s", for messages.
std::string describe(const Range& range);

inline constexpr Range kCoordinateRange{-100, 100, "m"};  // positions, workspace corners, plane offsets
inline constexpr double kMaxWorkspaceSpan = 50;           // [m] on each axis
inline constexpr Range kLengthRange{1e-3, 10, "m"};  // an object's or the gripper's edges, radius, length, mesh extent
inline constexpr Range kEnvironmentLengthRange{1e-3, kMaxWorkspaceSpan, "m"};  // a static part's
inline constexpr Range kMassRange{1e-3, 1e4, "kg"};
inline constexpr Range kFrictionRange{0, 10, ""};
inline constexpr Range kGripperSpeedRange{0.02, 5, "m/s"};
inline constexpr Range kForceLimitRange{1, 1e6, "N"};
inline constexpr Range kWeightRange{0, 1000, ""};  // each c_w weight
inline constexpr Range kThresholdRange{1e-9, 1e6, ""};
inline constexpr Range kFragilityRange{1, 1e6, ""};  // ≥ 1 keeps the search's bound admissible
inline constexpr Range kReferenceEnergyRange{1e-6, 1e9, "J"};
inline constexpr Range kMeshScaleRange{1e-4, 1e4, ""};

// Checked before assimp parses a file: its size, and, for PLY, the counts its header claims
// (assimp reserves memory for them: 2e9 vertices in a 242-byte file took 18.5 GB).
inline constexpr std::uintmax_t kMaxMeshFileBytes = 64u << 20;
inline constexpr std::size_t kMaxMeshTriangles = 1'000'000;
inline constexpr std::size_t kMaxMeshVertices = 3 * kMaxMeshTriangles;

}  // namespace sda
