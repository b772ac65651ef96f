// Reads a triangle mesh from an OBJ, STL or PLY file, within common/scene/scene_limits.h's caps.
#pragma once

#include <filesystem>

#include "common/geometry/triangle_mesh.h"

namespace sda {

// All meshes of the file merged into one, vertices scaled by `scale` and identical vertices
// joined. Throws std::runtime_error naming the file when it cannot be read, is past a cap (size,
// triangles, a PLY header's counts), has a vertex that is not finite, or holds no triangles.
TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale);

}  // namespace sda
