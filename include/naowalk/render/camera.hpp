#pragma once
// Cameras that follow a target point (normally the torso) from fixed directions, and the matrices
// the renderer uses, exposed so callers can project world points to pixels.

#include <optional>
#include <string_view>

#include "naowalk/common/types.hpp"
#include "naowalk/render/render_options.hpp"

namespace naowalk::render {

// Where the camera sits relative to its target (world frame, robot walking along +x).
enum class CameraMode {
  kSide,          // on the robot's right (-y), looking along +y; +x points right in the image
  kFront,         // ahead of the robot (+x), looking along -x; +y points right in the image
  kTop,           // straight above, looking down; +x right, +y up in the image
  kThreeQuarter,  // front-right, azimuth -45 degrees (between kFront and kSide)
};

// A camera at distance (m) from target_W, in the direction of mode, raised by elevation_deg above
// the horizontal (ignored by kTop, which looks straight down).
struct Camera {
  CameraMode mode = CameraMode::kThreeQuarter;
  Vec3 target_W{0.0, 0.0, 0.3};
  double distance = 1.5;
  double elevation_deg = 20.0;
};

// "side", "front", "top", "three-quarter".
const char* Name(CameraMode mode);

// The mode with that Name(); InputError listing the choices otherwise.
CameraMode ParseCameraMode(std::string_view name);

// Throws InputError unless target_W is finite, distance > 0 and elevation_deg in [-89, 89].
void Validate(const Camera& camera);

// The camera's position in the world (m).
Vec3 EyePosition(const Camera& camera);

// World -> eye transform (OpenGL convention: eye looks along its -z, +y up, +x right), the
// MODELVIEW matrix of the world frame.
Mat4 ViewMatrix(const Camera& camera);

// Eye -> clip transform (OpenGL perspective with the vertical fov, aspect width/height, near and
// far planes of options), the PROJECTION matrix.
Mat4 ProjectionMatrix(const RenderOptions& options);

// The image position (pixels, x right from the left edge, y down from the top edge; pixel (i, j)
// covers [i, i+1) x [j, j+1)) where p_W is drawn, or nullopt when p_W is not in front of the
// camera.
std::optional<Vec2> ProjectToPixel(const Camera& camera, const RenderOptions& options,
                                   const Vec3& p_W);

}  // namespace naowalk::render
