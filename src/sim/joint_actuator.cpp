#include "naowalk/sim/joint_actuator.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

namespace {

constexpr double kTimeSlack = 1e-9;  // s, for times that are sums of physics steps

void RequireAtLeast(const char* name, double value, double lo) {
  RequireFinite(name, value);
  RequireInput(value >= lo, name, lo == 0.0 ? ">= 0" : "> 0", value);
}

}  // namespace

void Validate(const ActuatorOptions& o) {
  RequireAtLeast("actuator board_period", o.board_period_s, 0.0);
  RequireAtLeast("actuator command_latency", o.command_latency_s, 0.0);
  RequireAtLeast("actuator response_time", o.response_time_s, 0.0);
  RequireFinite("actuator response_damping", o.response_damping);
  RequireInput(o.response_damping > 0.0, "actuator response_damping", "> 0", o.response_damping);
  RequireAtLeast("actuator response_speed", o.response_speed, 0.0);
  RequireAtLeast("actuator backlash", o.backlash_rad, 0.0);
  RequireFinite("actuator full_torque_error", o.full_torque_error_rad);
  RequireInput(o.full_torque_error_rad > 0.0, "actuator full_torque_error", "> 0",
               o.full_torque_error_rad);
  RequireAtLeast("actuator damping_time", o.damping_time_s, 0.0);
  RequireAtLeast("actuator gear_ratio", o.gear_ratio, 0.0);
  if (o.gear_ratio > 0.0) {
    RequireFinite("actuator motor_no_load_speed", o.motor_no_load_speed);
    RequireInput(o.motor_no_load_speed > 0.0, "actuator motor_no_load_speed", "> 0",
                 o.motor_no_load_speed);
    RequireFinite("actuator motor_stall_torque", o.motor_stall_torque);
    RequireInput(o.motor_stall_torque > 0.0, "actuator motor_stall_torque", "> 0",
                 o.motor_stall_torque);
  }
  RequireAtLeast("actuator motor_coulomb_friction", o.motor_coulomb_friction, 0.0);
  RequireAtLeast("actuator motor_viscous_friction", o.motor_viscous_friction, 0.0);
  RequireFinite("actuator gear_efficiency", o.gear_efficiency);
  RequireInput(o.gear_efficiency > 0.0 && o.gear_efficiency <= 1.0, "actuator gear_efficiency",
               "in (0, 1]", o.gear_efficiency);
}

double MotorTorqueLimit(const ActuatorOptions& o, double omega, double stiffness, double effort) {
  const double current_limit = stiffness * effort;
  if (o.gear_ratio <= 0.0) return current_limit;
  // The same line bounds both directions: braking is limited like driving (a conservative bound:
  // a DC motor brakes at least as hard as it drives).
  const double line = o.gear_efficiency * o.gear_ratio * o.motor_stall_torque *
                      (1.0 - o.gear_ratio * std::abs(omega) / o.motor_no_load_speed);
  return std::clamp(line, 0.0, current_limit);
}

double JointCoulombFriction(const ActuatorOptions& o) {
  return std::max(o.gear_ratio, 1.0) * o.motor_coulomb_friction;
}

double JointViscousFriction(const ActuatorOptions& o) {
  const double ratio = std::max(o.gear_ratio, 1.0);
  return ratio * ratio * o.motor_viscous_friction;
}

double DeadBand(double deflection, double backlash) {
  const double half = 0.5 * backlash;
  if (deflection > half) return deflection - half;
  if (deflection < -half) return deflection + half;
  return 0.0;
}

JointActuator::JointActuator(const ActuatorOptions& options, double dt, double effort)
    : options_(options), dt_(dt), effort_(effort) {
  Validate(options_);
  RequireInput(dt > 0.0, "actuator physics step", "> 0 s", dt);
  RequireInput(effort > 0.0, "actuator effort", "> 0 N m", effort);
  history_.assign(static_cast<std::size_t>(std::ceil(options_.command_latency_s / dt_ - 1e-9)) + 1,
                  0.0);
}

void JointActuator::Reset(double angle) {
  std::fill(history_.begin(), history_.end(), angle);
  newest_ = 0;
  started_ = false;
  reference_ = motor_ = angle;
  motor_rate_ = 0.0;
}

MotorCommand JointActuator::Step(double t, double setpoint, double angle, double speed,
                                 double stiffness) {
  // The setpoint stream, delayed by the command latency (a ring one step per entry).
  newest_ = (newest_ + 1) % history_.size();
  history_[newest_] = setpoint;
  const double delayed = history_[(newest_ + 1) % history_.size()];
  updated_ = !started_ || t + kTimeSlack >= next_update_t_;
  if (updated_) {
    reference_ = delayed;
    next_update_t_ = (started_ ? next_update_t_ : t) + std::max(options_.board_period_s, dt_);
    started_ = true;
  }
  // The motor side: the identified second-order lag (one Runge-Kutta 4 step), speed-limited.
  if (options_.response_time_s > 0.0) {
    const double T = options_.response_time_s, D = options_.response_damping;
    const double u = reference_;
    const auto accel = [T, D, u](double y, double v) {
      return (u - y - 2.0 * D * T * v) / (T * T);
    };
    const double y0 = motor_, v0 = motor_rate_, h = dt_;
    const double k1y = v0, k1v = accel(y0, v0);
    const double k2y = v0 + 0.5 * h * k1v, k2v = accel(y0 + 0.5 * h * k1y, v0 + 0.5 * h * k1v);
    const double k3y = v0 + 0.5 * h * k2v, k3v = accel(y0 + 0.5 * h * k2y, v0 + 0.5 * h * k2v);
    const double k4y = v0 + h * k3v, k4v = accel(y0 + h * k3y, v0 + h * k3v);
    double rate = v0 + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    double step = h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
    if (options_.response_speed > 0.0) {
      const double limit = options_.response_speed;
      rate = std::clamp(rate, -limit, limit);
      step = std::clamp(step, -limit * h, limit * h);
    }
    motor_ += step;
    motor_rate_ = rate;
  } else {
    motor_rate_ = (reference_ - motor_) / dt_;
    motor_ = reference_;
  }
  return Drive(angle, speed, stiffness);
}

MotorCommand JointActuator::Drive(double angle, double speed, double stiffness) const {
  MotorCommand command;
  command.stiffness = effort_ / options_.full_torque_error_rad;
  command.damping = command.stiffness * options_.damping_time_s;
  const double deflection = DeadBand(motor_ - angle, options_.backlash_rad);
  if (options_.backlash_rad > 0.0 && deflection == 0.0) {
    // Within the play the link is free: no torque at all.
    command.position = angle;
    command.velocity = speed;
    command.max_torque = 0.0;
    return command;
  }
  // The spring acts on the deflection beyond the dead band: its rest angle is the link's angle
  // plus that much.
  command.position = angle + deflection;
  command.velocity = motor_rate_;
  command.max_torque = MotorTorqueLimit(options_, speed, stiffness, effort_);
  return command;
}

}  // namespace naowalk::sim
