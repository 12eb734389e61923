#pragma once
// An indexed triangle mesh with per-vertex normals: what a mesh file holds (model::LoadMesh), what
// Bullet builds collision hulls from, and what the renderer draws (its primitives included).

#include <array>
#include <vector>

#include "naowalk/common/types.hpp"

namespace naowalk::model {

// Triangles index vertices counter-clockwise seen from outside (right-handed, so the outward
// normal is (v1 - v0) x (v2 - v0)). normals has one unit vector per vertex.
struct TriangleMesh {
  std::vector<Vec3> vertices;                 // m, in the mesh's own frame
  std::vector<Vec3> normals;                  // unit, one per vertex
  std::vector<std::array<int, 3>> triangles;  // vertex indices
};

}  // namespace naowalk::model
