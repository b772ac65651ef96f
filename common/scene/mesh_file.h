// Reads a triangle mesh from an OBJ, STL, PLY (or any other assimp-readable) file.
#pragma once

#include <filesystem>

#include "common/geometry/triangle_mesh.h"

namespace sda {

// All meshes of the file merged into one, vertices scaled by `scale` and identical vertices
// joined. Throws std::runtime_error naming the file when it cannot be read or holds no triangles.
TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale);

}  // namespace sda
