#include "naowalk/render/camera.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;

// Azimuth (rad, from +x towards +y) of the direction from the target to the eye.
double Azimuth(CameraMode mode) {
  switch (mode) {
    case CameraMode::kSide:
      return -0.5 * std::numbers::pi;
    case CameraMode::kFront:
    case CameraMode::kTop:
      return 0.0;
    case CameraMode::kThreeQuarter:
      return -0.25 * std::numbers::pi;
  }
  NAOWALK_INVARIANT(false, "unknown camera mode");
}
}  // namespace

const char* Name(CameraMode mode) {
  switch (mode) {
    case CameraMode::kSide:
      return "side";
    case CameraMode::kFront:
      return "front";
    case CameraMode::kTop:
      return "top";
    case CameraMode::kThreeQuarter:
      return "three-quarter";
  }
  NAOWALK_INVARIANT(false, "unknown camera mode");
}

CameraMode ParseCameraMode(std::string_view name) {
  for (const CameraMode mode :
       {CameraMode::kSide, CameraMode::kFront, CameraMode::kTop, CameraMode::kThreeQuarter}) {
    if (name == Name(mode)) return mode;
  }
  throw InputError("camera must be one of side, front, top, three-quarter, got '" +
                   std::string(name) + "'");
}

void Validate(const Camera& camera) {
  for (int i = 0; i < 3; ++i) RequireFinite("camera target", camera.target_W[i]);
  RequireInput(camera.distance > 0.0 && std::isfinite(camera.distance), "camera distance",
               "finite and > 0 m", camera.distance);
  RequireInput(camera.elevation_deg >= -89.0 && camera.elevation_deg <= 89.0,
               "camera elevation_deg", "in [-89, 89] degrees", camera.elevation_deg);
}

Vec3 EyePosition(const Camera& camera) {
  if (camera.mode == CameraMode::kTop) return camera.target_W + Vec3(0.0, 0.0, camera.distance);
  const double elevation = camera.elevation_deg * kDegToRad;
  const double azimuth = Azimuth(camera.mode);
  const Vec3 direction(std::cos(elevation) * std::cos(azimuth),
                       std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  return camera.target_W + camera.distance * direction;
}

Mat4 ViewMatrix(const Camera& camera) {
  const Vec3 p_W_eye = EyePosition(camera);
  const Vec3 forward_W = (camera.target_W - p_W_eye).normalized();
  // Looking straight down there is no horizontal forward; +y is the image's up instead of +z.
  const Vec3 up_hint_W = camera.mode == CameraMode::kTop ? Vec3::UnitY() : Vec3::UnitZ();
  const Vec3 right_W = forward_W.cross(up_hint_W).normalized();
  const Vec3 up_W = right_W.cross(forward_W);
  Mat3 R_EW;  // rows: the eye's x (right), y (up), z (backwards) axes in world coordinates
  R_EW.row(0) = right_W.transpose();
  R_EW.row(1) = up_W.transpose();
  R_EW.row(2) = -forward_W.transpose();
  Mat4 view = Mat4::Identity();
  view.topLeftCorner<3, 3>() = R_EW;
  view.topRightCorner<3, 1>() = -R_EW * p_W_eye;
  return view;
}

Mat4 ProjectionMatrix(const RenderOptions& options) {
  const double f = 1.0 / std::tan(0.5 * options.fov_deg * kDegToRad);
  const double aspect = static_cast<double>(options.width) / static_cast<double>(options.height);
  const double n = options.near_m;
  const double far = options.far_m;
  Mat4 projection = Mat4::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (far + n) / (n - far);
  projection(2, 3) = 2.0 * far * n / (n - far);
  projection(3, 2) = -1.0;
  return projection;
}

std::optional<Vec2> ProjectToPixel(const Camera& camera, const RenderOptions& options,
                                   const Vec3& p_W) {
  const Vec4 clip = ProjectionMatrix(options) * ViewMatrix(camera) * p_W.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const double ndc_x = clip.x() / clip.w();
  const double ndc_y = clip.y() / clip.w();
  return Vec2(0.5 * (ndc_x + 1.0) * options.width, 0.5 * (1.0 - ndc_y) * options.height);
}

}  // namespace naowalk::render
