#include "naowalk/control/pose_tolerance.hpp"

namespace naowalk::control {

namespace {

double AngleBetween(const Iso3& a, const Iso3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace

PoseErrors ComputePoseErrors(const kinematics::FootToFootPoses& desired,
                             const kinematics::FootToFootPoses& achieved) {
  return {(achieved.X_S_torso.translation() - desired.X_S_torso.translation()).norm(),
          AngleBetween(desired.X_S_torso, achieved.X_S_torso),
          (achieved.X_S_swing.translation() - desired.X_S_swing.translation()).norm(),
          AngleBetween(desired.X_S_swing, achieved.X_S_swing)};
}

bool Within(const PoseErrors& errors, const PoseTolerance& tolerance) {
  return errors.torso_position_m <= tolerance.position_m &&
         errors.swing_position_m <= tolerance.position_m &&
         errors.torso_angle_rad <= tolerance.torso_angle_rad &&
         errors.swing_angle_rad <= tolerance.swing_angle_rad;
}

}  // namespace naowalk::control
