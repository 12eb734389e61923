#include "naowalk/model/mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include "naowalk/common/error.hpp"
#include "naowalk/common/sandbox.hpp"

namespace naowalk::model {

namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

void AddNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& X_file_parent,
             const Vec3& scale, TriangleMesh& out) {
  const Eigen::Matrix4d X_file_node = X_file_parent * ToEigen(node.mTransformation);
  // Normals follow the inverse transpose of the linear part (node transform, then scale).
  const Mat3 linear = scale.asDiagonal() * X_file_node.topLeftCorner<3, 3>();
  const Mat3 normal_map = linear.inverse().transpose();
  for (unsigned int m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned int v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector4d p_file = X_file_node * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      out.vertices.push_back(p_file.head<3>().cwiseProduct(scale));
      const Vec3 n =
          mesh.HasNormals()
              ? Vec3(normal_map * Vec3(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z))
              : Vec3::Zero();
      // Degenerate faces can leave a zero normal; any unit vector keeps the lighting finite.
      out.normals.push_back(n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ());
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                               first + static_cast<int>(face.mIndices[1]),
                               first + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) {
    AddNode(scene, *node.mChildren[c], X_file_node, scale, out);
  }
}

// The mesh as assimp reads it; runs in the sandbox's child. aiProcess_ValidateDataStructure
// refuses a scene whose meshes or faces point at elements it does not have.
TriangleMesh ImportMesh(const std::string& path, const Vec3& scale) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError("mesh file '" + path + "' cannot be read: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  AddNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, mesh);
  if (mesh.triangles.empty()) {
    throw InputError("mesh file '" + path + "' holds no triangles");
  }
  return mesh;
}

// The mesh as bytes through the sandbox's pipe: the two counts, then the three arrays.
template <class T>
void Append(std::string& bytes, const T* data, std::size_t count) {
  bytes.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

std::string Encode(const TriangleMesh& mesh) {
  std::string bytes;
  const std::size_t counts[2] = {mesh.vertices.size(), mesh.triangles.size()};
  Append(bytes, counts, 2);
  Append(bytes, mesh.vertices.data(), mesh.vertices.size());
  Append(bytes, mesh.normals.data(), mesh.normals.size());
  Append(bytes, mesh.triangles.data(), mesh.triangles.size());
  return bytes;
}

TriangleMesh Decode(const std::string& bytes) {
  std::size_t counts[2];
  NAOWALK_INVARIANT(bytes.size() >= sizeof counts, "a mesh from the sandbox has its counts");
  std::memcpy(counts, bytes.data(), sizeof counts);
  const std::size_t vertex_bytes = counts[0] * sizeof(Vec3);
  const std::size_t triangle_bytes = counts[1] * sizeof(std::array<int, 3>);
  NAOWALK_INVARIANT(bytes.size() == sizeof counts + 2 * vertex_bytes + triangle_bytes,
                    "a mesh from the sandbox has the size its counts give");
  TriangleMesh mesh;
  mesh.vertices.resize(counts[0]);
  mesh.normals.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  const char* p = bytes.data() + sizeof counts;
  std::memcpy(static_cast<void*>(mesh.vertices.data()), p, vertex_bytes);
  std::memcpy(static_cast<void*>(mesh.normals.data()), p + vertex_bytes, vertex_bytes);
  std::memcpy(static_cast<void*>(mesh.triangles.data()), p + 2 * vertex_bytes, triangle_bytes);
  return mesh;
}

}  // namespace

TriangleMesh LoadMesh(const std::string& path, const Vec3& scale) {
  // The formats URDF models use. assimp reads many more, but some of its importers hang on
  // malformed files (its PLY reader loops on a truncated header), so the rest are refused.
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".stl" && extension != ".dae" && extension != ".obj") {
    throw InputError("mesh file '" + path + "' is not STL (.stl), Collada (.dae) or OBJ (.obj)");
  }
  // assimp runs in a child process: on malformed files its importers have crashed (Collada) and
  // asked for gigabytes (a Collada index list), which must not take naowalk down.
  const SandboxResult result = RunSandboxed([&] { return Encode(ImportMesh(path, scale)); });
  switch (result.outcome) {
    case SandboxOutcome::kReturned:
      return Decode(result.bytes);
    case SandboxOutcome::kThrew:
      throw InputError(result.failure);
    case SandboxOutcome::kAborted:
      break;
  }
  throw InputError("mesh file '" + path + "' cannot be read: assimp " + result.failure);
}

}  // namespace naowalk::model
