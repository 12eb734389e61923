#pragma once
// The robot's state from its own sensors, never from the simulation's truth: the torso's and the
// swing sole's positions by forward kinematics of the measured leg angles from the support sole,
// tilted by the difference between the IMU's attitude and the kinematic one (the sole rolling on
// an edge); the centre of mass from them (three_mass_model.hpp), its velocity by a filtered
// difference, and the divergent component of motion
// xi = c + c' / omega of the LIPM (the capture point; Englsberger et al. 2015, "Three-dimensional
// bipedal walking control based on divergent component of motion", IEEE T-RO). The attitude is a
// complementary filter: the gyroscope integrated, pulled toward the accelerometer's tilt.

#include "naowalk/common/imu_reading.hpp"
#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/control/ground_pose.hpp"
#include "naowalk/control/three_mass_model.hpp"

namespace naowalk::control {

struct TorsoEstimatorOptions {
  double omega = 5.72;                   // 1/s, sqrt(g / zc) of the LIPM (zc 0.30 m)
  double attitude_time_constant = 1.0;   // s, the accelerometer's pull on the integrated gyro
  double velocity_time_constant = 0.02;  // s, low-pass of the differenced position
  ThreeMassModel masses{};               // the torso alone by default
};

// Throws InputError for a non-positive omega or time constant.
void Validate(const TorsoEstimatorOptions& options);

struct TorsoEstimate {
  Vec2 torso_W = Vec2::Zero();  // m, torso over the ground, world frame
  Vec2 p_W = Vec2::Zero();      // m, centre of mass over the ground
  Vec2 v_W = Vec2::Zero();      // m/s, its velocity
  Vec2 dcm_W = Vec2::Zero();    // m, xi = p + v / omega
  double roll = 0.0;            // rad, torso attitude from the IMU
  double pitch = 0.0;           // rad
};

class TorsoEstimator {
 public:
  explicit TorsoEstimator(const TorsoEstimatorOptions& options);

  // Starts over from rest at the state the next Update measures.
  void Reset() { started_ = false; }

  // One cycle of dt s (> 0): the support sole's pose in the world, the encoders and the IMU.
  // A change of support re-bases the differencing, so the estimate does not jump with it.
  const TorsoEstimate& Update(double dt, Foot support, const GroundPose& X_W_support,
                              const LegAngles& q_measured, const ImuReading& imu);

  // The torso and centre of mass over the ground from one support sole (the position part of
  // Update, without its filters): the kinematic torso and swing sole, turned about the support
  // sole by the tilt the attitude (roll, pitch) has beyond the kinematic one. Sets the estimate's
  // torso_W and p_W.
  void PlaceOverGround(Foot support, const GroundPose& X_W_support, const LegAngles& q_measured,
                       TorsoEstimate& estimate) const;

  const TorsoEstimate& Estimate() const { return estimate_; }

 private:
  TorsoEstimatorOptions options_;
  TorsoEstimate estimate_;
  bool started_ = false;
  Foot support_ = Foot::kLeft;
  Vec2 p_previous_ = Vec2::Zero();
};

}  // namespace naowalk::control
