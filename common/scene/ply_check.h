// A PLY file checked whole before assimp reads it. Debian's assimp is built with its assertions
// on: a truncated file, or a face of fewer than three vertices, aborts the process inside its
// triangulation (found by tests/fuzz/fuzz_scene). So every element the header declares must be
// there, every face must list 3 to 1,000 vertices, and each of them must exist.
#pragma once

#include <cstdint>
#include <string>

namespace sda {

// Empty when `bytes` are a complete PLY file within common/scene/scene_limits.h's caps;
// otherwise what is wrong with it.
std::string ply_problem(const std::string& bytes);

}  // namespace sda
