#include "naowalk/control/pose_tolerance.hpp"

#include <catch2/catch.hpp>

using naowalk::Iso3;
using naowalk::Vec3;
using naowalk::control::ComputePoseErrors;

TEST_CASE("Pose errors: position distance and rotation angle of each end effector", "[control]") {
  naowalk::kinematics::FootToFootPoses desired{Iso3::Identity(), Iso3::Identity()};
  desired.X_S_torso.translation() = Vec3(0.01, 0.02, 0.3);
  naowalk::kinematics::FootToFootPoses achieved = desired;
  achieved.X_S_torso.translation() += Vec3(0.0, 0.003, 0.004);  // 5 mm
  achieved.X_S_swing.linear() = Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix();
  const auto errors = ComputePoseErrors(desired, achieved);
  CHECK(errors.torso_position_m == Approx(0.005));
  CHECK(errors.torso_angle_rad == Approx(0.0).margin(1e-12));
  CHECK(errors.swing_position_m == Approx(0.0).margin(1e-12));
  CHECK(errors.swing_angle_rad == Approx(0.1));

  naowalk::control::PoseTolerance tolerance;
  CHECK_FALSE(naowalk::control::Within(errors, tolerance));  // 5 mm > 2 mm
  tolerance.position_m = 0.006;
  CHECK(naowalk::control::Within(errors, tolerance));
  tolerance.swing_angle_rad = 0.05;
  CHECK_FALSE(naowalk::control::Within(errors, tolerance));
}
