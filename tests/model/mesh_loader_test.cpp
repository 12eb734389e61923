#include "naowalk/model/mesh_loader.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "naowalk/common/error.hpp"
#include "stl_box.hpp"
#include "test_support.hpp"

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

TEST_CASE("a mesh file assimp asks gigabytes for is refused, in a child process (fuzzing)",
          "[model]") {
  // Two triangles with a corrupt index list: assimp's Collada importer asked for 3 GB on it.
  const auto dae = std::filesystem::temp_directory_path() / "naowalk_mesh_loader_greedy.dae";
  std::ofstream(dae)
      << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<library_geometries><geometry id=\"tri\" name=\"tri\"><mesh>\n"
         "<source id=\"tri-pos\"><float_array id=\"tri-pos-array\" count=\"9\">0 0 0 1 0 0 0 1 0"
         "</float_array><technique_common><accessor source=\"#tri-pos-array\" count=\"3\" "
         "stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
         "<vertices id=\"tri-vtx\"><input semantic=\"POSITION\" source=\"#tri-pos\"/></vertices>\n"
         "<triangles count=\"2\"><input semantic=\"VERTEX\" source=\"#tri-vtx\" offset=\"0\"/>"
         "<p>0\xcb"
         "1 2</p></triangles>\n"
         "</mesh></geometry></library_geometries>\n"
         "<library_visual_scenes><visual_scene id=\"scene\"><node id=\"n\">"
         "<instance_geometry url=\"#tri\"/></node></visual_scene></library_visual_scenes>\n"
         "<scene><in\xcbstance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
  const long before = naowalk::testing::PeakResidentKb();
  CHECK_THROWS_WITH(LoadMesh(dae.string()), Catch::Contains(dae.string()));
  CHECK(naowalk::testing::PeakResidentKb() - before < 100 * 1024);
  std::filesystem::remove(dae);
}

}  // namespace
}  // namespace naowalk::model
