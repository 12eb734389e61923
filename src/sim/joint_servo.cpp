#include "naowalk/sim/joint_servo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

JointServo::JointServo(const ServoLimits& limits) : limits_(limits) {
  RequireInput(limits.lower <= limits.upper, "servo lower limit", "<= the upper limit",
               limits.lower);
  RequireInput(limits.max_velocity > 0.0, "servo max_velocity", "> 0", limits.max_velocity);
  RequireInput(limits.max_effort >= 0.0, "servo max_effort", ">= 0", limits.max_effort);
  Reset(0.0);
}

void JointServo::Reset(double angle) {
  RequireFinite("servo angle", angle);
  setpoint_ = std::clamp(angle, limits_.lower, limits_.upper);
  target_ = setpoint_;
  rate_ = 0.0;
  velocity_ = 0.0;
}

void JointServo::SetTarget(double angle, double speed_fraction, double spread_s) {
  RequireFinite("servo target", angle);
  RequireInput(speed_fraction > 0.0 && speed_fraction <= 1.0, "speed_fraction", "in (0, 1]",
               speed_fraction);
  RequireInput(spread_s >= 0.0, "servo spread time", ">= 0 s", spread_s);
  target_ = std::clamp(angle, limits_.lower, limits_.upper);
  rate_ = speed_fraction * limits_.max_velocity;
  if (spread_s > 0.0) rate_ = std::min(rate_, std::abs(target_ - setpoint_) / spread_s);
}

void JointServo::SetStiffness(double stiffness) {
  RequireInput(stiffness >= 0.0 && stiffness <= 1.0, "stiffness", "in [0, 1]", stiffness);
  stiffness_ = stiffness;
}

void JointServo::Advance(double dt) {
  RequireInput(dt > 0.0, "servo dt", "> 0", dt);
  const double max_step = rate_ * dt;
  const double step = std::clamp(target_ - setpoint_, -max_step, max_step);
  setpoint_ += step;
  velocity_ = step / dt;
}

double QuantiseEncoder(double angle) {
  constexpr double kResolution = 0.1 * std::numbers::pi / 180.0;
  return std::round(angle / kResolution) * kResolution;
}

}  // namespace naowalk::sim
