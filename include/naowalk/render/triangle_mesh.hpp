#pragma once
// Indexed triangle meshes with per-vertex normals: the tessellated primitives the renderer draws.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace naowalk::render {

// Triangles indices[3k], indices[3k+1], indices[3k+2], counter-clockwise seen from outside
// (right-handed, so the outward normal is (p1 - p0) x (p2 - p0)); normals are unit length.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;
};

// The cube [-1, 1]^3 with flat faces (24 vertices, 12 triangles); scale by a box's half extents.
TriangleMesh MakeUnitBox();

// The closed cylinder of radius 1 around z, z in [-0.5, 0.5], with `segments` (>= 3) sides, smooth
// side normals and flat caps; scale by (radius, radius, length).
TriangleMesh MakeUnitCylinder(int segments);

// The sphere of radius 1 as `slices` (>= 3) meridians by `stacks` (>= 2) parallels, smooth normals.
TriangleMesh MakeUnitSphere(int slices, int stacks);

}  // namespace naowalk::render
