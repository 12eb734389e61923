#include "naowalk/sim/joint_actuator.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {
namespace {

constexpr double kDt = 0.001;

// Motor 1 of the NAO's legs through the hip roll gearbox.
ActuatorOptions HipRollMotor() {
  ActuatorOptions o;
  o.gear_ratio = 201.3;
  o.motor_no_load_speed = 869.0;
  o.motor_stall_torque = 0.0595;
  o.gear_efficiency = 0.7;
  return o;
}

TEST_CASE("the motor's torque-speed line and its current limit bound the torque", "[sim]") {
  const ActuatorOptions o = HipRollMotor();
  const double stall = 0.7 * 201.3 * 0.0595;  // 8.38 N m at the joint
  const double no_load = 869.0 / 201.3;       // 4.32 rad/s at the joint
  // At rest the current limit (effort x stiffness) binds; the line only at speed.
  CHECK(MotorTorqueLimit(o, 0.0, 1.0, 3.348) == Approx(3.348));
  CHECK(MotorTorqueLimit(o, 0.0, 1.0, 20.0) == Approx(stall));
  CHECK(MotorTorqueLimit(o, 0.5 * no_load, 1.0, 20.0) == Approx(0.5 * stall));
  CHECK(MotorTorqueLimit(o, -0.75 * no_load, 1.0, 20.0) == Approx(0.25 * stall));
  CHECK(MotorTorqueLimit(o, 1.2 * no_load, 1.0, 20.0) == 0.0);
  CHECK(MotorTorqueLimit(o, 0.9 * no_load, 1.0, 3.348) == Approx(0.1 * stall));
  // The current limit scales with stiffness.
  CHECK(MotorTorqueLimit(o, 0.0, 0.5, 3.348) == Approx(0.5 * 3.348));
  CHECK(MotorTorqueLimit(o, 0.0, 0.0, 3.348) == 0.0);
  // Without a motor model: the current limit alone.
  CHECK(MotorTorqueLimit(ActuatorOptions{}, 100.0, 0.8, 3.0) == Approx(2.4));
}

TEST_CASE("backlash is a dead band: no deflection within the play, the rest beyond it", "[sim]") {
  CHECK(DeadBand(0.004, 0.01) == 0.0);
  CHECK(DeadBand(-0.005, 0.01) == 0.0);
  CHECK(DeadBand(0.008, 0.01) == Approx(0.003));
  CHECK(DeadBand(-0.02, 0.01) == Approx(-0.015));
  CHECK(DeadBand(0.003, 0.0) == 0.003);
  // Within the play the link gets no torque at all.
  ActuatorOptions o;
  o.backlash_rad = 0.02;
  JointActuator actuator(o, kDt, 3.0);
  actuator.Reset(0.0);
  const MotorCommand free = actuator.Step(0.0, 0.005, 0.0, 0.0, 1.0);
  CHECK(free.max_torque == 0.0);
  const MotorCommand engaged = actuator.Step(0.001, 0.03, 0.0, 0.0, 1.0);
  CHECK(engaged.max_torque == Approx(3.0));
  CHECK(engaged.position == Approx(0.02));  // 0.03 less half the play
}

TEST_CASE("a step command appears after the latency, at the board's next update", "[sim]") {
  ActuatorOptions o;
  o.board_period_s = 0.01;
  o.command_latency_s = 0.01;
  JointActuator actuator(o, kDt, 3.0);
  actuator.Reset(0.0);
  int first_moved = -1;
  for (int k = 0; k < 100; ++k) {
    const double t = k * kDt;
    const double setpoint = t >= 0.0305 ? 0.2 : 0.0;  // from step 31 on
    const MotorCommand c = actuator.Step(t, setpoint, 0.0, 0.0, 1.0);
    if (first_moved < 0 && c.position != 0.0) first_moved = k;
  }
  // The board sees step 31's setpoint 10 ms later, at step 41; it updates at step 50.
  CHECK(first_moved == 50);
}

TEST_CASE("the motor side follows the identified second-order lag, speed-limited", "[sim]") {
  ActuatorOptions o;
  o.response_time_s = 0.02;
  o.response_damping = 0.8;
  JointActuator actuator(o, kDt, 3.0);
  actuator.Reset(0.0);
  double peak = 0.0, at_5T = 0.0;
  for (int k = 0; k < 400; ++k) {
    actuator.Step(k * kDt, 0.1, 0.0, 0.0, 1.0);
    peak = std::max(peak, actuator.MotorAngle());
    if (k == 100) at_5T = actuator.MotorAngle();
  }
  // Overshoot of a damping-0.8 lag: exp(-pi D / sqrt(1 - D^2)) = 1.5 %.
  CHECK(peak / 0.1 - 1.0 ==
        Approx(std::exp(-std::numbers::pi * 0.8 / std::sqrt(1.0 - 0.64))).epsilon(0.15));
  CHECK(std::abs(at_5T - 0.1) < 0.005);
  CHECK(actuator.MotorAngle() == Approx(0.1).epsilon(1e-3));

  o.response_speed = 2.0;
  JointActuator limited(o, kDt, 3.0);
  limited.Reset(0.0);
  double previous = 0.0, fastest = 0.0;
  for (int k = 0; k < 300; ++k) {
    limited.Step(k * kDt, 1.0, 0.0, 0.0, 1.0);
    fastest = std::max(fastest, (limited.MotorAngle() - previous) / kDt);
    previous = limited.MotorAngle();
  }
  CHECK(fastest == Approx(2.0).epsilon(1e-9));
}

TEST_CASE("the spring carries the full effort at the full-torque error", "[sim]") {
  ActuatorOptions o;
  o.full_torque_error_rad = 0.04;
  o.damping_time_s = 0.02;
  JointActuator actuator(o, kDt, 3.2);
  actuator.Reset(0.0);
  const MotorCommand c = actuator.Step(0.0, 0.0, 0.0, 0.0, 1.0);
  CHECK(c.stiffness == Approx(3.2 / 0.04));
  CHECK(c.damping == Approx(3.2 / 0.04 * 0.02));
}

TEST_CASE("a second branch of the motor gets a spring of its own to the same motor side", "[sim]") {
  ActuatorOptions o;
  o.backlash_rad = 0.01;
  JointActuator actuator(o, kDt, 3.0);
  actuator.Reset(0.0);
  const MotorCommand first = actuator.Step(0.0, 0.2, 0.05, 0.0, 1.0);
  // The motor side is at the setpoint (no lag): each branch's rest angle is its own angle plus
  // its deflection beyond the dead band.
  CHECK(actuator.MotorAngle() == Approx(0.2));
  CHECK(first.position == Approx(0.05 + (0.2 - 0.05 - 0.005)));
  const MotorCommand same = actuator.Drive(0.05, 0.0, 1.0);
  CHECK(same.position == first.position);
  CHECK(same.max_torque == first.max_torque);
  const MotorCommand other = actuator.Drive(0.12, 0.0, 1.0);
  CHECK(other.position == Approx(0.12 + (0.2 - 0.12 - 0.005)));
  CHECK(other.stiffness == first.stiffness);
  CHECK(actuator.Drive(0.197, 0.0, 1.0).max_torque == 0.0);  // within the play: free
}

TEST_CASE("the motor's friction reaches the joint through the gearbox", "[sim]") {
  ActuatorOptions o = HipRollMotor();
  o.motor_coulomb_friction = 2e-4;
  o.motor_viscous_friction = 2.3e-7;
  CHECK(JointCoulombFriction(o) == Approx(201.3 * 2e-4));
  CHECK(JointViscousFriction(o) == Approx(201.3 * 201.3 * 2.3e-7));
  o.gear_ratio = 0.0;  // no gearbox: the motor's own figures
  CHECK(JointCoulombFriction(o) == Approx(2e-4));
  o.motor_viscous_friction = -1.0;
  CHECK_THROWS_WITH(Validate(o), Catch::Contains("actuator motor_viscous_friction"));
}

TEST_CASE("bad actuator figures are refused by name", "[sim]") {
  ActuatorOptions o;
  o.gear_efficiency = 1.5;
  CHECK_THROWS_WITH(JointActuator(o, kDt, 3.0), Catch::Contains("actuator gear_efficiency"));
  o = ActuatorOptions{};
  o.gear_ratio = 130.85;  // a gearbox needs its motor's figures
  CHECK_THROWS_WITH(JointActuator(o, kDt, 3.0), Catch::Contains("actuator motor_no_load_speed"));
  o = ActuatorOptions{};
  o.full_torque_error_rad = 0.0;
  CHECK_THROWS_AS(JointActuator(o, kDt, 3.0), InputError);
}

}  // namespace
}  // namespace naowalk::sim
