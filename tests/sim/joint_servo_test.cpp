#include "naowalk/sim/joint_servo.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {
namespace {

const ServoLimits kLimits{-1.0, 2.0, 4.0, 3.0};  // rad, rad, rad/s, N m

TEST_CASE("the setpoint ramps at fraction x max velocity and stops on the target", "[sim]") {
  JointServo servo(kLimits);
  servo.Reset(0.0);
  servo.SetTarget(1.0, 0.25);  // 1 rad/s
  const double dt = 1e-3;
  for (int k = 1; k <= 999; ++k) {
    servo.Advance(dt);
    REQUIRE(servo.Setpoint() == Approx(k * 1e-3).epsilon(1e-12));
    REQUIRE(servo.SetpointVelocity() == Approx(1.0).epsilon(1e-9));
  }
  servo.Advance(dt);
  servo.Advance(dt);
  CHECK(servo.Setpoint() == Approx(1.0).epsilon(1e-12));
  CHECK(servo.SetpointVelocity() == 0.0);
}

TEST_CASE("a new target mid-way turns the ramp around", "[sim]") {
  JointServo servo(kLimits);
  servo.Reset(0.5);
  servo.SetTarget(1.5, 1.0);
  servo.Advance(0.01);  // +0.04
  servo.SetTarget(0.0, 0.5);
  servo.Advance(0.01);  // -0.02
  CHECK(servo.Setpoint() == Approx(0.52));
  CHECK(servo.SetpointVelocity() == Approx(-2.0));
}

TEST_CASE("a spread target is reached evenly over the spread time, never above the speed cap",
          "[sim]") {
  JointServo servo(kLimits);
  servo.Reset(0.0);
  servo.SetTarget(0.02, 1.0, 0.02);  // 1 rad/s evenly, below the 4 rad/s cap
  for (int k = 1; k <= 20; ++k) {
    servo.Advance(1e-3);
    REQUIRE(servo.Setpoint() == Approx(k * 1e-3).epsilon(1e-9));
  }
  CHECK(servo.Setpoint() == Approx(0.02).epsilon(1e-12));
  servo.Advance(1e-3);
  CHECK(servo.SetpointVelocity() == 0.0);
  // A far target: the spread would ask 50 rad/s, the cap (fraction 0.5 x 4 rad/s) holds.
  servo.SetTarget(1.02, 0.5, 0.02);
  servo.Advance(1e-3);
  CHECK(servo.SetpointVelocity() == Approx(2.0));
  REQUIRE_THROWS_WITH(servo.SetTarget(0.0, 0.5, -1.0),
                      Catch::Contains("servo spread time must be >= 0 s"));
}

TEST_CASE("targets and resets are clamped to the joint limits", "[sim]") {
  JointServo servo(kLimits);
  servo.Reset(5.0);
  CHECK(servo.Setpoint() == 2.0);
  servo.SetTarget(-7.0, 1.0);
  CHECK(servo.Target() == -1.0);
}

TEST_CASE("stiffness scales the torque limit", "[sim]") {
  JointServo servo(kLimits);
  CHECK(servo.MaxTorque() == 3.0);
  servo.SetStiffness(0.4);
  CHECK(servo.MaxTorque() == Approx(1.2));
  servo.SetStiffness(0.0);
  CHECK(servo.MaxTorque() == 0.0);
  CHECK_THROWS_AS(servo.SetStiffness(1.5), InputError);
}

TEST_CASE("bad servo inputs are rejected with their names", "[sim]") {
  JointServo servo(kLimits);
  CHECK_THROWS_WITH(servo.SetTarget(0.0, 0.0), Catch::Contains("speed_fraction must be in (0, 1]"));
  CHECK_THROWS_WITH(servo.SetTarget(0.0, 1.5), Catch::Contains("speed_fraction"));
  CHECK_THROWS_WITH(servo.SetTarget(std::nan(""), 0.5),
                    Catch::Contains("servo target must be finite"));
  CHECK_THROWS_AS(JointServo(ServoLimits{0.0, 1.0, 0.0, 1.0}), InputError);
  CHECK_THROWS_AS(JointServo(ServoLimits{1.0, 0.0, 1.0, 1.0}), InputError);
}

TEST_CASE("encoder readings lie on the 0.1 degree grid, nearest first", "[sim]") {
  const double step = 0.1 * std::numbers::pi / 180.0;
  CHECK(QuantiseEncoder(0.0) == 0.0);
  CHECK(QuantiseEncoder(0.49 * step) == 0.0);
  CHECK(QuantiseEncoder(0.51 * step) == Approx(step));
  CHECK(QuantiseEncoder(-3.7 * step) == Approx(-4.0 * step));
  const double angle = 0.123456;
  CHECK(std::abs(QuantiseEncoder(angle) - angle) <= 0.5 * step);
}

}  // namespace
}  // namespace naowalk::sim
