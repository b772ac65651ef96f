#include "common/scene/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "common/scene/ply_check.h"
#include "common/scene/scene_limits.h"
#include "common/util/text_file.h"

namespace sda {
namespace {

std::runtime_error refused(const std::filesystem::path& file, const std::string& why) {
  return std::runtime_error("mesh file " + file.string() + " " + why);
}

}  // namespace

TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale) {
  if (!std::filesystem::is_regular_file(file)) throw refused(file, "does not exist or is not a file");
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".obj" && extension != ".stl" && extension != ".ply")
    throw refused(file, "is not .obj, .stl or .ply");
  const std::uintmax_t size = std::filesystem::file_size(file);
  if (size > kMaxMeshFileBytes)
    throw refused(file, "is " + std::to_string(size) + " bytes, more than " + std::to_string(kMaxMeshFileBytes));
  Assimp::Importer importer;
  // Keep only geometry: normals, colours and materials play no part in contact or cost.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_COLORS | aiComponent_TEXCOORDS | aiComponent_MATERIALS);
  const unsigned steps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_RemoveComponent |
                         aiProcess_SortByPType | aiProcess_FindDegenerates;
  const aiScene* scene = nullptr;
  if (extension == ".ply") {
    // Read once: checked whole (ply_check.h), then parsed from the same bytes.
    const std::string bytes = read_text_file(file);
    if (std::string problem = ply_problem(bytes); !problem.empty()) throw refused(file, problem);
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), steps, "ply");
  } else {
    scene = importer.ReadFile(file.string(), steps);
  }
  if (scene == nullptr) throw refused(file, std::string("could not be read: ") + importer.GetErrorString());

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw refused(file, "has a vertex that is not finite (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                ", " + std::to_string(p.z) + ")");
      mesh.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over by SortByPType
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw refused(file, "holds no triangles");
  if (mesh.triangles.size() > kMaxMeshTriangles)
    throw refused(file, "holds " + std::to_string(mesh.triangles.size()) + " triangles, more than " +
                            std::to_string(kMaxMeshTriangles));
  return mesh;
}

}  // namespace sda
