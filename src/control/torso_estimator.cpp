#include "naowalk/control/torso_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace naowalk::control {

void Validate(const TorsoEstimatorOptions& o) {
  const auto positive = [](const char* name, double value) {
    RequireFinite(name, value);
    RequireInput(value > 0.0, name, "> 0", value);
  };
  positive("estimator omega", o.omega);
  positive("estimator attitude time constant", o.attitude_time_constant);
  positive("estimator velocity time constant", o.velocity_time_constant);
}

TorsoEstimator::TorsoEstimator(const TorsoEstimatorOptions& options) : options_(options) {
  Validate(options_);
  Validate(options_.masses);
}

void TorsoEstimator::PlaceOverGround(Foot support, const GroundPose& X_W_support,
                                     const LegAngles& q_measured, TorsoEstimate& e) const {
  const kinematics::FootToFootPoses fk = kinematics::FootToFootFk(support, q_measured);
  // Roll and pitch of the kinematic torso (a flat sole); the rest of the IMU's tilt is the sole's.
  const Mat3& R = fk.X_S_torso.linear();
  const double roll_fk = std::atan2(R(2, 1), R(2, 2));
  const double pitch_fk = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const Mat3 R_tilt = (Eigen::AngleAxisd(e.roll - roll_fk, Vec3::UnitX()) *
                       Eigen::AngleAxisd(e.pitch - pitch_fk, Vec3::UnitY()))
                          .toRotationMatrix();
  e.torso_W = X_W_support.Apply((R_tilt * fk.X_S_torso.translation()).head<2>());
  const Vec2 swing_W = X_W_support.Apply((R_tilt * fk.X_S_swing.translation()).head<2>());
  const Vec2 support_W(X_W_support.x, X_W_support.y);
  const Mat3 R_W_torso =
      Eigen::AngleAxisd(X_W_support.yaw, Vec3::UnitZ()).toRotationMatrix() * R_tilt * R;
  const bool left = support == Foot::kLeft;
  e.p_W = CenterOfMass(options_.masses, e.torso_W, R_W_torso, left ? support_W : swing_W,
                       left ? swing_W : support_W);
}

const TorsoEstimate& TorsoEstimator::Update(double dt, Foot support, const GroundPose& X_W_support,
                                            const LegAngles& q_measured, const ImuReading& imu) {
  NAOWALK_INVARIANT(dt > 0.0, "estimator period must be positive");
  TorsoEstimate& e = estimate_;
  const Vec3& a = imu.accel;
  const double roll_accel = std::atan2(a.y(), a.z());
  const double pitch_accel = std::atan2(-a.x(), std::hypot(a.y(), a.z()));
  if (!started_) {
    e.roll = roll_accel;
    e.pitch = pitch_accel;
  } else {
    // Small-angle attitude rates from the body rates, then the accelerometer's pull.
    const double pull = dt / (options_.attitude_time_constant + dt);
    e.roll += dt * imu.gyro.x();
    e.pitch += dt * imu.gyro.y();
    e.roll += pull * (roll_accel - e.roll);
    e.pitch += pull * (pitch_accel - e.pitch);
  }
  PlaceOverGround(support, X_W_support, q_measured, e);
  const Vec2 p = e.p_W;
  if (!started_) {
    e.v_W.setZero();
  } else {
    // A new support sole: difference against the old position seen from the new sole.
    const Vec2 previous = support == support_ ? p_previous_ : p - e.v_W * dt;
    const double keep = options_.velocity_time_constant / (options_.velocity_time_constant + dt);
    e.v_W = keep * e.v_W + (1.0 - keep) * (p - previous) / dt;
  }
  e.p_W = p;
  e.dcm_W = p + e.v_W / options_.omega;
  p_previous_ = p;
  support_ = support;
  started_ = true;
  return e;
}

}  // namespace naowalk::control
