#include "naowalk/render/primitive_meshes.hpp"

#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {
using model::TriangleMesh;
using V3 = Vec3;

int AddVertex(TriangleMesh& mesh, const V3& position, const V3& normal) {
  mesh.vertices.push_back(position);
  mesh.normals.push_back(normal.normalized());
  return static_cast<int>(mesh.vertices.size() - 1);
}

void AddTriangle(TriangleMesh& mesh, int a, int b, int c) { mesh.triangles.push_back({a, b, c}); }

// A quad a-b-c-d, counter-clockwise seen from outside, as two triangles.
void AddQuad(TriangleMesh& mesh, int a, int b, int c, int d) {
  AddTriangle(mesh, a, b, c);
  AddTriangle(mesh, a, c, d);
}
}  // namespace

TriangleMesh MakeUnitBox() {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      V3 normal = V3::Zero();
      normal[axis] = sign;
      // u, v span the face so that u x v = normal.
      V3 u = V3::Zero();
      V3 v = V3::Zero();
      u[(axis + 1) % 3] = 1.0;
      v[(axis + 2) % 3] = sign;
      const int a = AddVertex(mesh, normal - u - v, normal);
      const int b = AddVertex(mesh, normal + u - v, normal);
      const int c = AddVertex(mesh, normal + u + v, normal);
      const int d = AddVertex(mesh, normal - u + v, normal);
      AddQuad(mesh, a, b, c, d);
    }
  }
  return mesh;
}

TriangleMesh MakeUnitCylinder(int segments) {
  RequireInput(segments >= 3, "cylinder segments", ">= 3", segments);
  TriangleMesh mesh;
  auto corner = [segments](int i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    return V3(std::cos(angle), std::sin(angle), 0.0);
  };
  // Side: bottom and top rings with radial normals.
  const int side = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const V3 radial = corner(i);
    AddVertex(mesh, radial - 0.5 * V3::UnitZ(), radial);
    AddVertex(mesh, radial + 0.5 * V3::UnitZ(), radial);
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    AddQuad(mesh, side + 2 * i, side + 2 * j, side + 2 * j + 1, side + 2 * i + 1);
  }
  // Caps: a centre vertex and a ring each, flat normals.
  for (const double sign : {1.0, -1.0}) {
    const V3 normal = sign * V3::UnitZ();
    const int centre = AddVertex(mesh, 0.5 * normal, normal);
    for (int i = 0; i < segments; ++i) AddVertex(mesh, corner(i) + 0.5 * normal, normal);
    for (int i = 0; i < segments; ++i) {
      const int a = centre + 1 + i;
      const int b = centre + 1 + (i + 1) % segments;
      if (sign > 0.0) {
        AddTriangle(mesh, centre, a, b);
      } else {
        AddTriangle(mesh, centre, b, a);
      }
    }
  }
  return mesh;
}

TriangleMesh MakeUnitSphere(int slices, int stacks) {
  RequireInput(slices >= 3, "sphere slices", ">= 3", slices);
  RequireInput(stacks >= 2, "sphere stacks", ">= 2", stacks);
  TriangleMesh mesh;
  // (stacks + 1) rings of (slices + 1) vertices, the seam duplicated; poles are degenerate rings.
  for (int s = 0; s <= stacks; ++s) {
    const double polar = std::numbers::pi * s / stacks;  // 0 at +z
    for (int i = 0; i <= slices; ++i) {
      const double azimuth = 2.0 * std::numbers::pi * i / slices;
      const V3 p(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                 std::cos(polar));
      AddVertex(mesh, p, p);
    }
  }
  const auto row = slices + 1;
  for (int s = 0; s < stacks; ++s) {
    for (int i = 0; i < slices; ++i) {
      const int top_left = s * row + i;
      const int bottom_left = top_left + row;
      // Skip the zero-area triangles at the poles.
      if (s != 0) AddTriangle(mesh, top_left, bottom_left, top_left + 1);
      if (s + 1 != stacks) {
        AddTriangle(mesh, top_left + 1, bottom_left, bottom_left + 1);
      }
    }
  }
  return mesh;
}

}  // namespace naowalk::render
