#include "naowalk/render/primitive_meshes.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "naowalk/common/error.hpp"

using naowalk::model::TriangleMesh;
using V3 = naowalk::Vec3;

namespace {

// Volume enclosed by a closed, outward-wound mesh (divergence theorem).
double Volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const V3& a = mesh.vertices[t[0]];
    volume += a.dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return volume;
}

using Key = std::tuple<long, long, long>;
Key KeyOf(const V3& p) {
  return {std::lround(p.x() * 1e5), std::lround(p.y() * 1e5), std::lround(p.z() * 1e5)};
}

// Every directed edge (by vertex position) is matched by exactly one reversed edge: the surface is
// closed and consistently wound. Zero-length edges are ignored.
bool ClosedAndConsistent(const TriangleMesh& mesh) {
  std::map<std::pair<Key, Key>, int> edges;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const Key from = KeyOf(mesh.vertices[t[e]]);
      const Key to = KeyOf(mesh.vertices[t[(e + 1) % 3]]);
      if (from != to) ++edges[{from, to}];
    }
  }
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

// Unit normals, every vertex normal on the outer side of each triangle using it, no degenerate
// triangles.
void CheckNormals(const TriangleMesh& mesh) {
  REQUIRE(mesh.normals.size() == mesh.vertices.size());
  for (const V3& n : mesh.normals) CHECK(n.norm() == Approx(1.0).epsilon(1e-9));
  for (const auto& t : mesh.triangles) {
    const V3& a = mesh.vertices[t[0]];
    const V3 face = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    REQUIRE(face.norm() > 1e-6);
    for (int e = 0; e < 3; ++e) CHECK(face.dot(mesh.normals[t[e]]) > 0.0);
  }
}

}  // namespace

TEST_CASE("The unit box is the closed cube [-1, 1]^3 with flat outward normals", "[render]") {
  const TriangleMesh box = naowalk::render::MakeUnitBox();
  CHECK(box.vertices.size() == 24U);
  CHECK(box.triangles.size() == 12U);
  CheckNormals(box);
  CHECK(ClosedAndConsistent(box));
  CHECK(Volume(box) == Approx(8.0));
  for (const V3& p : box.vertices) CHECK(p.cwiseAbs().maxCoeff() == 1.0);
}

TEST_CASE("The unit cylinder is a closed prism of radius 1 and length 1", "[render]") {
  for (const int segments : {3, 7, 24}) {
    const TriangleMesh cylinder = naowalk::render::MakeUnitCylinder(segments);
    CheckNormals(cylinder);
    CHECK(ClosedAndConsistent(cylinder));
    // A regular n-gon of circumradius 1 has area n/2 sin(2 pi / n).
    CHECK(Volume(cylinder) ==
          Approx(0.5 * segments * std::sin(2.0 * std::numbers::pi / segments)).epsilon(1e-6));
    for (const V3& p : cylinder.vertices) {
      CHECK(std::abs(p.z()) <= 0.5);
      CHECK(p.head<2>().norm() <= 1.0 + 1e-9);
    }
  }
  REQUIRE_THROWS_AS(naowalk::render::MakeUnitCylinder(2), naowalk::InputError);
}

TEST_CASE("The unit sphere is closed, on radius 1, with normals along the radius", "[render]") {
  const TriangleMesh sphere = naowalk::render::MakeUnitSphere(24, 12);
  CheckNormals(sphere);
  CHECK(ClosedAndConsistent(sphere));
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
    CHECK(sphere.vertices[i].norm() == Approx(1.0).epsilon(1e-9));
    CHECK((sphere.normals[i] - sphere.vertices[i]).norm() < 1e-9);
  }
  // An inscribed polyhedron: a little less than 4/3 pi, more so with fewer facets.
  const double coarse = Volume(naowalk::render::MakeUnitSphere(8, 4));
  const double fine = Volume(sphere);
  CHECK(fine < 4.0 / 3.0 * std::numbers::pi);
  CHECK(fine > 0.95 * 4.0 / 3.0 * std::numbers::pi);
  CHECK(coarse < fine);
  REQUIRE_THROWS_AS(naowalk::render::MakeUnitSphere(3, 1), naowalk::InputError);
}
