#include "naowalk/render/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

TriangleMesh LoadMeshFile(const std::string& path) {
  Assimp::Importer importer;
  // Only triangles are wanted; points and lines in the file are dropped.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw InputError("mesh file '" + path + "' cannot be read: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if ((part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || !part->HasNormals()) continue;
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const aiVector3D& n = part->mNormals[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      Eigen::Vector3f normal(n.x, n.y, n.z);
      // Degenerate faces can leave a zero normal; any unit vector keeps the lighting finite.
      mesh.normals.push_back(normal.norm() > 0.0F ? normal.normalized() : Eigen::Vector3f::UnitZ());
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(first + face.mIndices[k]);
    }
  }
  if (mesh.indices.empty()) throw InputError("mesh file '" + path + "' holds no triangles");
  return mesh;
}

}  // namespace naowalk::render
