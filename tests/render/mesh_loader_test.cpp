#include "naowalk/render/mesh_loader.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <fstream>

#include "naowalk/common/error.hpp"
#include "render_test_support.hpp"

using naowalk::render::TriangleMesh;

namespace {
// Writes mesh as an ASCII STL file, every vertex multiplied by scale.
void WriteStl(const TriangleMesh& mesh, float scale, const std::string& path) {
  std::ofstream out(path);
  out << "solid test\n";
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
    const Eigen::Vector3f& a = mesh.positions[mesh.indices[k]];
    const Eigen::Vector3f n = (mesh.positions[mesh.indices[k + 1]] - a)
                                  .cross(mesh.positions[mesh.indices[k + 2]] - a)
                                  .normalized();
    out << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3f p = scale * mesh.positions[mesh.indices[k + e]];
      out << "   vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << "\n";
    }
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}
}  // namespace

TEST_CASE("LoadMeshFile reads the triangles of an STL file", "[render]") {
  const naowalk::testing::TempDir dir("mesh");
  const std::string path = dir.File("cube.stl");
  WriteStl(naowalk::render::MakeUnitBox(), 0.25F, path);
  const TriangleMesh mesh = naowalk::render::LoadMeshFile(path);
  CHECK(mesh.indices.size() == 36U);
  REQUIRE(mesh.normals.size() == mesh.positions.size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9F);
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9F);
  for (const Eigen::Vector3f& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  CHECK((lo - Eigen::Vector3f::Constant(-0.25F)).norm() < 1e-6F);
  CHECK((hi - Eigen::Vector3f::Constant(0.25F)).norm() < 1e-6F);
  for (const Eigen::Vector3f& n : mesh.normals) CHECK(n.norm() == Approx(1.0F).epsilon(1e-5));
}

TEST_CASE("LoadMeshFile names the path of a missing or empty mesh", "[render]") {
  const naowalk::testing::TempDir dir("mesh");
  REQUIRE_THROWS_WITH(naowalk::render::LoadMeshFile(dir.File("absent.stl")),
                      Catch::Contains("absent.stl"));
  const std::string empty = dir.File("empty.stl");
  std::ofstream(empty) << "solid nothing\nendsolid nothing\n";
  REQUIRE_THROWS_AS(naowalk::render::LoadMeshFile(empty), naowalk::InputError);
}
