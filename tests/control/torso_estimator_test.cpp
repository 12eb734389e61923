#include "naowalk/control/torso_estimator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "naowalk/control/plan_check.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"

namespace naowalk::control {
namespace {

constexpr double kZc = 0.30;
const double kOmega = std::sqrt(9.81 / kZc);

// Leg angles putting the torso at (x, y, zc) over the left sole (the support, at the origin),
// upright, with the right sole flat at (0, -0.1).
LegAngles AnglesFor(ik::FootToFootIk& ik, const Vec2& torso, const LegAngles& guess) {
  Iso3 X_S_torso = Iso3::Identity();
  X_S_torso.translation() = Vec3(torso.x(), torso.y(), kZc);
  Iso3 X_S_swing = Iso3::Identity();
  X_S_swing.translation() = Vec3(0.0, -0.1, 0.0);
  const ik::IkResult r = ik.Solve(Foot::kLeft, X_S_torso, X_S_swing, guess,
                                  ik::IkMethod::kLevenbergMarquardt, ik::IkOptions{});
  REQUIRE(r.status == ik::IkStatus::kConverged);
  return r.q;
}

ImuReading Upright(double t) { return {t, Vec3::Zero(), Vec3(0.0, 0.0, 9.81)}; }

TEST_CASE("on a pure LIPM the estimate's capture point is the analytic one", "[control]") {
  TorsoEstimatorOptions options;
  options.omega = kOmega;
  TorsoEstimator estimator(options);
  ik::FootToFootIk ik;
  const Vec2 p(0.01, 0.0);  // the ZMP
  const Vec2 c0(-0.02, -0.03), v0(0.12, 0.10);
  const Vec2 xi0 = c0 + v0 / kOmega;
  LegAngles q = BentKneeGuess();
  const double dt = 0.02;
  double largest = 0.0;
  for (int k = 0; k <= 12; ++k) {
    const double t = k * dt;
    // c(t) = p + (c0 - p) cosh(w t) + v0 / w sinh(w t), the LIPM over a fixed ZMP.
    const Vec2 c = p + (c0 - p) * std::cosh(kOmega * t) + v0 / kOmega * std::sinh(kOmega * t);
    q = AnglesFor(ik, c, q);
    const TorsoEstimate& e = estimator.Update(dt, Foot::kLeft, {}, q, Upright(t));
    CHECK((e.p_W - c).norm() < 1e-6);  // the torso alone: the centre of mass is the torso
    if (t < 0.1) continue;             // the velocity filter settles
    // xi(t) = p + (xi0 - p) e^(w t): the capture point runs away from the ZMP exponentially.
    const Vec2 xi = p + (xi0 - p) * std::exp(kOmega * t);
    largest = std::max(largest, (e.dcm_W - xi).norm());
  }
  INFO("largest capture-point error " << largest << " m");
  // The lag of a 20 ms filter on the velocity of a LIPM accelerating at up to 2.5 m/s^2.
  CHECK(largest < 0.008);
  CHECK(largest > 1e-5);  // an estimate, not the analytic value itself
}

TEST_CASE("a sole rolled on its edge moves the torso estimate by the IMU's extra tilt",
          "[control]") {
  TorsoEstimator estimator(TorsoEstimatorOptions{});
  ik::FootToFootIk ik;
  const LegAngles q = AnglesFor(ik, {0.0, -0.05}, BentKneeGuess());
  // The accelerometer feels 0.05 rad of roll that the flat-footed kinematics does not show.
  const double roll = 0.05;
  const ImuReading tilted{0.0, Vec3::Zero(),
                          Vec3(0.0, 9.81 * std::sin(roll), 9.81 * std::cos(roll))};
  const TorsoEstimate& e = estimator.Update(0.02, Foot::kLeft, {}, q, tilted);
  CHECK(e.roll == Approx(roll));
  // Turned about the sole's x axis: y -> y cos(roll) - z sin(roll).
  CHECK(e.torso_W.y() == Approx(-0.05 * std::cos(roll) - kZc * std::sin(roll)).margin(1e-4));
  CHECK(e.torso_W.x() == Approx(0.0).margin(1e-4));
}

TEST_CASE("a change of support does not make the velocity estimate jump", "[control]") {
  TorsoEstimator estimator(TorsoEstimatorOptions{});
  ik::FootToFootIk ik;
  const LegAngles q = AnglesFor(ik, {0.0, -0.05}, BentKneeGuess());
  estimator.Update(0.02, Foot::kLeft, {}, q, Upright(0.0));
  estimator.Update(0.02, Foot::kLeft, {}, q, Upright(0.02));
  // The robot has not moved, but the estimate now stands on the right sole: the other chain
  // gives the same position, and the velocity keeps its value.
  const Vec2 before = estimator.Estimate().p_W;
  const TorsoEstimate& e = estimator.Update(0.02, Foot::kRight, {0.0, -0.1, 0.0}, q, Upright(0.04));
  CHECK((e.p_W - before).norm() < 1e-6);
  CHECK(e.v_W.norm() < 1e-9);
}

}  // namespace
}  // namespace naowalk::control
