#pragma once
// The tessellated primitives the renderer draws URDF boxes, cylinders and spheres with.

#include "naowalk/model/triangle_mesh.hpp"

namespace naowalk::render {

// The cube [-1, 1]^3 with flat faces (24 vertices, 12 triangles); scale by a box's half extents.
model::TriangleMesh MakeUnitBox();

// The closed cylinder of radius 1 around z, z in [-0.5, 0.5], with `segments` (>= 3) sides, smooth
// side normals and flat caps; scale by (radius, radius, length).
model::TriangleMesh MakeUnitCylinder(int segments);

// The sphere of radius 1 as `slices` (>= 3) meridians by `stacks` (>= 2) parallels, smooth normals.
model::TriangleMesh MakeUnitSphere(int slices, int stacks);

}  // namespace naowalk::render
