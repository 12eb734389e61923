#pragma once
// A joint controller that behaves like ALMotion setAngles(names, angles, fractionMaxSpeed)
// (NAO reference §6.3-6.4): the setpoint moves toward the commanded angle at no more than
// fraction x the joint's maximum velocity, re-planned every physics step (as the NAO's joint
// boards interpolate); a torque-limited position controller tracks the setpoint, and stiffness in
// [0, 1] scales its torque limit. This class holds the setpoint logic; the simulation applies the
// torque-limited tracking (BulletWorld::SetJointMotor).

namespace naowalk::sim {

// The figures of one joint that the servo needs.
struct ServoLimits {
  double lower = 0.0;         // rad
  double upper = 0.0;         // rad
  double max_velocity = 0.0;  // rad/s, > 0
  double max_effort = 0.0;    // N m, >= 0 (torque limit at stiffness 1)
};

// One joint's setpoint generator.
class JointServo {
 public:
  // Throws InputError for lower > upper or max_velocity <= 0 or max_effort < 0.
  explicit JointServo(const ServoLimits& limits);

  // Holds the joint where it is: setpoint = target = angle (clamped to the limits), rad.
  void Reset(double angle);
  // New target (clamped to the limits, rad) reached at speed_fraction x max_velocity;
  // speed_fraction must be in (0, 1]. With spread_s > 0 the setpoint moves there evenly over
  // spread_s (never faster than that speed): the NAO's joint boards interpolate a command over
  // the control period instead of jumping at full speed and waiting (README.md, Joint servos).
  void SetTarget(double angle, double speed_fraction, double spread_s = 0.0);
  // Stiffness in [0, 1]; 0 leaves the joint free, 1 allows the full effort.
  void SetStiffness(double stiffness);
  // Moves the setpoint toward the target by at most speed_fraction x max_velocity x dt (s > 0).
  void Advance(double dt);

  double Setpoint() const { return setpoint_; }          // rad, ALMotion's "command" angle
  double SetpointVelocity() const { return velocity_; }  // rad/s over the last Advance
  double Target() const { return target_; }              // rad
  double Stiffness() const { return stiffness_; }
  double MaxTorque() const { return stiffness_ * limits_.max_effort; }  // N m
  const ServoLimits& Limits() const { return limits_; }

 private:
  ServoLimits limits_;
  double setpoint_ = 0.0;
  double target_ = 0.0;
  double rate_ = 0.0;  // rad/s, the setpoint's speed toward the target
  double velocity_ = 0.0;
  double stiffness_ = 1.0;
};

// The NAO's magnetic rotary encoders resolve 0.1 degree (NAO reference §6.1): the reading
// closest to angle (rad) on that grid.
double QuantiseEncoder(double angle);

}  // namespace naowalk::sim
