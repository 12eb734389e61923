#pragma once
// The project's NAO URDF standing upright, shared by the render tests and the render benchmark:
// the model, its joint angles and world link poses, and the 2D box its visuals project into.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "naowalk/model/standing_pose.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/render/camera.hpp"

namespace naowalk::testing {

// The NAO model of the source tree (NAOWALK_SOURCE_DIR is set by the test's CMake file).
inline model::UrdfModel LoadNao() {
  return model::LoadUrdfModel(std::string(NAOWALK_SOURCE_DIR) + "/urdf/nao.urdf");
}

// Every joint angle of model (UrdfModel::joints order): legs bent so that the torso origin is
// torso_height above both soles, every other joint at 0.
inline std::vector<double> StandingJoints(const model::UrdfModel& model, double torso_height) {
  std::vector<double> q(model.joints.size(), 0.0);
  const LegAngles legs = model::StandingLegAngles(model, torso_height);
  for (int i = 0; i < kLegJointCount; ++i) {
    q[static_cast<std::size_t>(model.JointIndex(kLegJointNames[static_cast<std::size_t>(i)]))] =
        legs[i];
  }
  return q;
}

// World poses of the links of the robot standing with its soles on z = 0, its torso origin
// torso_height above (x, y), facing +x.
inline std::vector<Iso3> StandingLinkPoses(const model::UrdfModel& model, double torso_height,
                                           double x = 0.0, double y = 0.0) {
  Iso3 X_W_torso = Iso3::Identity();
  X_W_torso.translation() = Vec3(x, y, torso_height);
  return model::LinkPoses(model, X_W_torso, StandingJoints(model, torso_height));
}

// An image-space box (pixels): [x_min, x_max] x [y_min, y_max].
struct PixelBox {
  double x_min = 1e9;
  double x_max = -1e9;
  double y_min = 1e9;
  double y_max = -1e9;
  bool Contains(double x, double y, double slack) const {
    return x >= x_min - slack && x <= x_max + slack && y >= y_min - slack && y <= y_max + slack;
  }
};

// The box that the sphere of radius r around p_W projects into: the projections of the corners
// of its enclosing world-axis cube bound it (a convex set projects into the hull of the cube's
// corners when all of them are in front of the camera).
inline PixelBox ProjectedBound(const render::Camera& camera, const render::RenderOptions& options,
                               const Vec3& p_W, double r) {
  PixelBox box;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 offset((corner & 1) != 0 ? r : -r, (corner & 2) != 0 ? r : -r,
                      (corner & 4) != 0 ? r : -r);
    const auto pixel = render::ProjectToPixel(camera, options, p_W + offset);
    if (!pixel) continue;
    box.x_min = std::min(box.x_min, pixel->x());
    box.x_max = std::max(box.x_max, pixel->x());
    box.y_min = std::min(box.y_min, pixel->y());
    box.y_max = std::max(box.y_max, pixel->y());
  }
  return box;
}

}  // namespace naowalk::testing
