#pragma once
// Triangle meshes read through assimp (STL, OBJ, DAE, ...): collision hulls for Bullet and
// visuals for the renderer.

#include <array>
#include <string>
#include <vector>

#include "naowalk/common/types.hpp"

namespace naowalk::sim {

// A triangle soup in the mesh file's frame (node transforms applied, then the scale), m.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
};

// Reads every mesh of the file, applies the scene's node transforms and then scale (per axis).
// Throws InputError naming the file when assimp cannot read it or it holds no triangles.
TriangleMesh LoadMesh(const std::string& path, const Vec3& scale = Vec3::Ones());

}  // namespace naowalk::sim
