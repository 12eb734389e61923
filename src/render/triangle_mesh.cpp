#include "naowalk/render/triangle_mesh.hpp"

#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {
using V3 = Eigen::Vector3f;

std::uint32_t AddVertex(TriangleMesh& mesh, const V3& position, const V3& normal) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal.normalized());
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void AddTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A quad a-b-c-d, counter-clockwise seen from outside, as two triangles.
void AddQuad(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
             std::uint32_t d) {
  AddTriangle(mesh, a, b, c);
  AddTriangle(mesh, a, c, d);
}
}  // namespace

TriangleMesh MakeUnitBox() {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {1.0F, -1.0F}) {
      V3 normal = V3::Zero();
      normal[axis] = sign;
      // u, v span the face so that u x v = normal.
      V3 u = V3::Zero();
      V3 v = V3::Zero();
      u[(axis + 1) % 3] = 1.0F;
      v[(axis + 2) % 3] = sign;
      const std::uint32_t a = AddVertex(mesh, normal - u - v, normal);
      const std::uint32_t b = AddVertex(mesh, normal + u - v, normal);
      const std::uint32_t c = AddVertex(mesh, normal + u + v, normal);
      const std::uint32_t d = AddVertex(mesh, normal - u + v, normal);
      AddQuad(mesh, a, b, c, d);
    }
  }
  return mesh;
}

TriangleMesh MakeUnitCylinder(int segments) {
  RequireInput(segments >= 3, "cylinder segments", ">= 3", segments);
  TriangleMesh mesh;
  const auto n = static_cast<std::uint32_t>(segments);
  auto corner = [segments](int i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    return V3(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)), 0.0F);
  };
  // Side: bottom and top rings with radial normals.
  const auto side = static_cast<std::uint32_t>(mesh.positions.size());
  for (int i = 0; i < segments; ++i) {
    const V3 radial = corner(i);
    AddVertex(mesh, radial - 0.5F * V3::UnitZ(), radial);
    AddVertex(mesh, radial + 0.5F * V3::UnitZ(), radial);
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    AddQuad(mesh, side + 2 * i, side + 2 * j, side + 2 * j + 1, side + 2 * i + 1);
  }
  // Caps: a centre vertex and a ring each, flat normals.
  for (const float sign : {1.0F, -1.0F}) {
    const V3 normal = sign * V3::UnitZ();
    const std::uint32_t centre = AddVertex(mesh, 0.5F * normal, normal);
    for (int i = 0; i < segments; ++i) AddVertex(mesh, corner(i) + 0.5F * normal, normal);
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = centre + 1 + i;
      const std::uint32_t b = centre + 1 + (i + 1) % n;
      if (sign > 0.0F) {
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
      const V3 p(static_cast<float>(std::sin(polar) * std::cos(azimuth)),
                 static_cast<float>(std::sin(polar) * std::sin(azimuth)),
                 static_cast<float>(std::cos(polar)));
      AddVertex(mesh, p, p);
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(stacks); ++s) {
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) {
      const std::uint32_t top_left = s * row + i;
      const std::uint32_t bottom_left = top_left + row;
      // Skip the zero-area triangles at the poles.
      if (s != 0) AddTriangle(mesh, top_left, bottom_left, top_left + 1);
      if (s + 1 != static_cast<std::uint32_t>(stacks)) {
        AddTriangle(mesh, top_left + 1, bottom_left, bottom_left + 1);
      }
    }
  }
  return mesh;
}

}  // namespace naowalk::render
