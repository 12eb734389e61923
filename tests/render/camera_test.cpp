#include "naowalk/render/camera.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"
#include "test_support.hpp"

using naowalk::InputError;
using naowalk::Mat3;
using naowalk::Mat4;
using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::Vec4;
using naowalk::render::Camera;
using naowalk::render::CameraMode;
using naowalk::render::RenderOptions;
using naowalk::testing::MaxAbsDiff;

namespace {
const CameraMode kModes[] = {CameraMode::kSide, CameraMode::kFront, CameraMode::kTop,
                             CameraMode::kThreeQuarter};

Vec3 ToEye(const Camera& camera, const Vec3& p_W) {
  return (naowalk::render::ViewMatrix(camera) * p_W.homogeneous()).head<3>();
}
}  // namespace

TEST_CASE("Every camera mode looks at its target from its distance", "[render]") {
  auto rng = naowalk::testing::SeededRng();
  for (const CameraMode mode : kModes) {
    Camera camera;
    camera.mode = mode;
    camera.target_W =
        Vec3(naowalk::testing::Uniform(rng, -2, 2), naowalk::testing::Uniform(rng, -2, 2),
             naowalk::testing::Uniform(rng, 0, 1));
    camera.distance = naowalk::testing::Uniform(rng, 0.5, 4.0);
    const Mat4 view = naowalk::render::ViewMatrix(camera);
    const Mat3 R = view.topLeftCorner<3, 3>();
    CHECK(MaxAbsDiff(R * R.transpose(), Mat3::Identity()) < 1e-12);
    CHECK(R.determinant() == Approx(1.0));
    CHECK(MaxAbsDiff(view.row(3), Vec4(0, 0, 0, 1).transpose()) == 0.0);
    CHECK(MaxAbsDiff(ToEye(camera, naowalk::render::EyePosition(camera)), Vec3::Zero()) < 1e-12);
    CHECK(MaxAbsDiff(ToEye(camera, camera.target_W), Vec3(0, 0, -camera.distance)) < 1e-12);
  }
}

TEST_CASE("Camera modes put the world axes where their description says", "[render]") {
  Camera camera;
  camera.target_W = Vec3(0.3, -0.2, 0.3);
  auto image_right = [&camera](const Vec3& axis_W) {
    return ToEye(camera, camera.target_W + axis_W).x();
  };
  auto image_up = [&camera](const Vec3& axis_W) {
    return ToEye(camera, camera.target_W + axis_W).y();
  };
  camera.mode = CameraMode::kSide;
  CHECK(image_right(Vec3::UnitX()) == Approx(1.0));
  CHECK(naowalk::render::EyePosition(camera).y() < camera.target_W.y());
  camera.mode = CameraMode::kFront;
  CHECK(image_right(Vec3::UnitY()) == Approx(1.0));
  CHECK(naowalk::render::EyePosition(camera).x() > camera.target_W.x());
  camera.mode = CameraMode::kTop;
  CHECK(image_right(Vec3::UnitX()) == Approx(1.0));
  CHECK(image_up(Vec3::UnitY()) == Approx(1.0));
  CHECK(MaxAbsDiff(naowalk::render::EyePosition(camera),
                   camera.target_W + Vec3(0, 0, camera.distance)) < 1e-12);
  camera.mode = CameraMode::kThreeQuarter;
  const Vec3 offset = naowalk::render::EyePosition(camera) - camera.target_W;
  CHECK(offset.x() == Approx(-offset.y()));
  CHECK(offset.x() > 0.0);
  // Elevation: the eye is raised by distance * sin(elevation) in every horizontal mode.
  CHECK(offset.z() ==
        Approx(camera.distance * std::sin(camera.elevation_deg * std::numbers::pi / 180)));
  CHECK(image_up(Vec3::UnitZ()) > 0.0);
}

TEST_CASE("ProjectToPixel maps the target to the image centre and the fov to the edges",
          "[render]") {
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  options.fov_deg = 50.0;
  for (const CameraMode mode : kModes) {
    Camera camera;
    camera.mode = mode;
    const auto centre = naowalk::render::ProjectToPixel(camera, options, camera.target_W);
    REQUIRE(centre.has_value());
    CHECK(MaxAbsDiff(*centre, Vec2(320, 240)) < 1e-9);
    // A point at the top of the vertical field of view, at the target's depth.
    const Mat4 eye_to_world = naowalk::render::ViewMatrix(camera).inverse();
    const double half_height = camera.distance * std::tan(25.0 * std::numbers::pi / 180.0);
    const Vec3 top_W = (eye_to_world * Vec4(0, half_height, -camera.distance, 1)).head<3>();
    const auto top = naowalk::render::ProjectToPixel(camera, options, top_W);
    REQUIRE(top.has_value());
    CHECK(MaxAbsDiff(*top, Vec2(320, 0)) < 1e-9);
    const Vec3 right_W =
        (eye_to_world * Vec4(half_height * 640.0 / 480.0, 0, -camera.distance, 1)).head<3>();
    CHECK(MaxAbsDiff(*naowalk::render::ProjectToPixel(camera, options, right_W), Vec2(640, 240)) <
          1e-9);
    const Vec3 behind_W = (eye_to_world * Vec4(0, 0, 1, 1)).head<3>();
    CHECK_FALSE(naowalk::render::ProjectToPixel(camera, options, behind_W).has_value());
  }
}

TEST_CASE("The projection matrix maps the near and far planes to depth -1 and 1", "[render]") {
  RenderOptions options;
  const Mat4 P = naowalk::render::ProjectionMatrix(options);
  const Vec4 near = P * Vec4(0, 0, -options.near_m, 1);
  const Vec4 far = P * Vec4(0, 0, -options.far_m, 1);
  CHECK(near.z() / near.w() == Approx(-1.0));
  CHECK(far.z() / far.w() == Approx(1.0));
}

TEST_CASE("Camera mode names round-trip and bad cameras are rejected", "[render]") {
  for (const CameraMode mode : kModes) {
    CHECK(naowalk::render::ParseCameraMode(naowalk::render::Name(mode)) == mode);
  }
  REQUIRE_THROWS_MATCHES(
      naowalk::render::ParseCameraMode("behind"), InputError,
      Catch::Message("camera must be one of side, front, top, three-quarter, got 'behind'"));
  Camera camera;
  camera.distance = 0.0;
  REQUIRE_THROWS_AS(naowalk::render::Validate(camera), InputError);
  camera = {};
  camera.elevation_deg = 90.0;
  REQUIRE_THROWS_AS(naowalk::render::Validate(camera), InputError);
  camera = {};
  camera.target_W.x() = std::nan("");
  REQUIRE_THROWS_AS(naowalk::render::Validate(camera), InputError);
  REQUIRE_NOTHROW(naowalk::render::Validate(Camera{}));
}
