#include "naowalk/model/mesh_loader.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "naowalk/common/error.hpp"
#include "stl_box.hpp"

namespace naowalk::model {
namespace {

TEST_CASE("an STL box loads as 12 outward triangles with the scale applied", "[model]") {
  const auto path = std::filesystem::temp_directory_path() / "naowalk_mesh_loader_box.stl";
  testing::WriteStlBox(path.string(), Vec3(0.1, 0.2, 0.3));
  const TriangleMesh mesh = LoadMesh(path.string(), Vec3(2.0, 1.0, 0.5));
  CHECK(mesh.triangles.size() == 12);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  CHECK(hi.x() == Approx(0.2));
  CHECK(hi.y() == Approx(0.2));
  CHECK(hi.z() == Approx(0.15));
  CHECK(lo.x() == Approx(-0.2));
  // Every face normal points away from the centre.
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<size_t>(t[2])];
    CHECK((b - a).cross(c - a).dot((a + b + c) / 3.0) > 0.0);
  }
  // One unit normal per vertex, on the outer side (the file's face normals, through the scale).
  REQUIRE(mesh.normals.size() == mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    CHECK(mesh.normals[v].norm() == Approx(1.0).epsilon(1e-9));
    CHECK(mesh.normals[v].dot(mesh.vertices[v]) > 0.0);
  }
  std::filesystem::remove(path);
}

TEST_CASE("an unreadable or empty mesh file is named in the error", "[model]") {
  CHECK_THROWS_WITH(LoadMesh("/nonexistent/box.stl"),
                    Catch::Contains("mesh file '/nonexistent/box.stl' cannot be read"));
  const auto empty = std::filesystem::temp_directory_path() / "naowalk_mesh_loader_empty.stl";
  std::ofstream(empty) << "solid nothing\nendsolid nothing\n";
  CHECK_THROWS_AS(LoadMesh(empty.string()), InputError);
  std::filesystem::remove(empty);
}

TEST_CASE("only STL, Collada and OBJ files are read (found by fuzzing)", "[model]") {
  // assimp's PLY reader loops for minutes on this truncated header; the loader never hands it one.
  const auto ply = std::filesystem::temp_directory_path() / "naowalk_mesh_loader_hang.ply";
  std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float\x01v x\n"
                        "property float y \n";
  CHECK_THROWS_WITH(LoadMesh(ply.string()),
                    Catch::Contains("is not STL (.stl), Collada (.dae) or OBJ (.obj)"));
  std::filesystem::remove(ply);
  // The extension's case does not matter.
  const auto upper = std::filesystem::temp_directory_path() / "naowalk_mesh_loader_box.STL";
  std::ofstream(upper) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                          "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  CHECK(LoadMesh(upper.string()).triangles.size() == 1);
  std::filesystem::remove(upper);
}

}  // namespace
}  // namespace naowalk::model
