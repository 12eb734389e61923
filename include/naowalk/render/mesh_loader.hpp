#pragma once
// Reading triangle meshes from files (URDF visual meshes) with assimp.

#include <string>

#include "naowalk/render/triangle_mesh.hpp"

namespace naowalk::render {

// All triangles of the file at path (any format assimp reads: STL, COLLADA, OBJ, ...), with node
// transforms applied and smooth normals where the file has none, in the file's units.
// InputError naming the path when the file is missing, unreadable or holds no triangles.
TriangleMesh LoadMeshFile(const std::string& path);

}  // namespace naowalk::render
