#pragma once
// Triangle meshes read through assimp (STL, COLLADA, OBJ: the formats URDF models use): the one
// mesh loader, for Bullet's collision hulls and the renderer's visuals alike.

#include <string>

#include "naowalk/common/types.hpp"
#include "naowalk/model/triangle_mesh.hpp"

namespace naowalk::model {

// Every triangle of the file in its frame: the scene's node transforms applied, then scale (per
// axis). Normals are the file's, or smooth ones where it has none, carried through the same
// transforms; points and lines are dropped. assimp reads the file in a child process
// (common/sandbox.hpp, 1 GiB, 10 s). InputError naming the file when its extension is none of
// .stl, .dae, .obj (any case), when assimp cannot read it, crashes on it or runs out of memory or
// time, or when it holds no triangles.
TriangleMesh LoadMesh(const std::string& path, const Vec3& scale = Vec3::Ones());

}  // namespace naowalk::model
