#include "naowalk/render/scene_validation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "humanoid_scene_support.hpp"
#include "naowalk/common/error.hpp"

using naowalk::InputError;
using naowalk::render::Scene;
using naowalk::render::Validate;

TEST_CASE("The humanoid scene is valid", "[render]") {
  REQUIRE_NOTHROW(Validate(naowalk::testing::HumanoidScene()));
  REQUIRE_NOTHROW(Validate(Scene{}));
}

TEST_CASE("Scene validation names the bad item", "[render]") {
  Scene scene = naowalk::testing::HumanoidScene();
  scene.shapes[0].geometry = naowalk::render::Box{naowalk::Vec3(0.1, -0.1, 0.1)};
  REQUIRE_THROWS_MATCHES(
      Validate(scene), InputError,
      Catch::Message("shape 0 box half_extents.y must be finite and > 0 m, got -0.1"));

  scene = naowalk::testing::HumanoidScene();
  scene.shapes[2].X_WS.translation().x() = std::nan("");
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("shape 2 pose X_WS must be finite"));

  scene = naowalk::testing::HumanoidScene();
  scene.shapes[3].geometry = naowalk::render::MeshFile{};
  REQUIRE_THROWS_MATCHES(Validate(scene), InputError,
                         Catch::Message("shape 3 mesh path must not be empty"));

  scene = naowalk::testing::HumanoidScene();
  scene.markers[1].radius = 0.0;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("marker 1 radius"));

  scene = naowalk::testing::HumanoidScene();
  scene.footprints[0].fill.a = 1.2F;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("footprint 0 fill"));

  scene = naowalk::testing::HumanoidScene();
  scene.polygons[0].line_width_px = 0.0;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("polygon 0 line_width_px"));

  scene = naowalk::testing::HumanoidScene();
  scene.polylines[0].points_W[3].z() = INFINITY;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("polyline 0 point"));

  scene = naowalk::testing::HumanoidScene();
  scene.floor.half_size = 0.0;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("floor half_size"));

  scene = naowalk::testing::HumanoidScene();
  scene.floor.minor_half_size = -1.0;
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("floor minor_half_size"));

  scene = naowalk::testing::HumanoidScene();
  scene.shapes[1].geometry = naowalk::render::MeshFile{"a.stl", naowalk::Vec3(1.0, 0.0, 1.0)};
  REQUIRE_THROWS_WITH(Validate(scene), Catch::StartsWith("shape 1 mesh scale"));
}
