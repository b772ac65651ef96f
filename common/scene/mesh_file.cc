#include "common/scene/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

namespace sda {

TriangleMesh load_mesh_file(const std::filesystem::path& file, double scale) {
  if (!std::filesystem::is_regular_file(file))
    throw std::runtime_error("mesh file " + file.string() + " does not exist or is not a file");
  Assimp::Importer importer;
  // Keep only geometry: normals, colours and materials play no part in contact or cost.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_COLORS | aiComponent_TEXCOORDS | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_RemoveComponent | aiProcess_SortByPType |
                                                              aiProcess_FindDegenerates);
  if (scene == nullptr)
    throw std::runtime_error("mesh file " + file.string() + " could not be read: " + importer.GetErrorString());

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over by SortByPType
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw std::runtime_error("mesh file " + file.string() + " holds no triangles");
  return mesh;
}

}  // namespace sda
