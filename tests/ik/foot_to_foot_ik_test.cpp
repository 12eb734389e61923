#include "naowalk/ik/foot_to_foot_ik.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "allocation_counter.hpp"
#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/lipm/walk_params.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace nk = naowalk::kinematics;
namespace ni = naowalk::ik;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::LegAngles;
using naowalk::testing::RotationAngle;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

namespace {

// Leg angles uniform within LegJointLimits(), both HipYawPitch equal.
LegAngles RandomAnglesWithinLimits(std::mt19937_64& rng) {
  const nk::JointLimits& limits = nk::LegJointLimits();
  LegAngles q;
  for (int i = 0; i < naowalk::kLegJointCount; ++i) {
    q(i) = Uniform(rng, limits.lower(i), limits.upper(i));
  }
  q(6) = q(0);
  return q;
}

// Largest position (m) and rotation (rad) error of FootToFootFk(support, q) against the targets.
std::pair<double, double> PoseErrors(Foot support, const LegAngles& q,
                                     const nk::FootToFootPoses& target) {
  const nk::FootToFootPoses poses = nk::FootToFootFk(support, q);
  const double position =
      std::max((poses.X_S_torso.translation() - target.X_S_torso.translation()).norm(),
               (poses.X_S_swing.translation() - target.X_S_swing.translation()).norm());
  const double rotation =
      std::max(RotationAngle(poses.X_S_torso.linear(), target.X_S_torso.linear()),
               RotationAngle(poses.X_S_swing.linear(), target.X_S_swing.linear()));
  return {position, rotation};
}

bool WithinLimits(const LegAngles& q) {
  const nk::JointLimits& limits = nk::LegJointLimits();
  return (q.array() >= limits.lower.array()).all() && (q.array() <= limits.upper.array()).all();
}

struct RoundTripStats {
  int successes = 0;
  long iterations = 0;
  int outside_limits = 0;
  int unequal_hip_yaw_pitch = 0;
  int non_finite = 0;
};

// 10,000 FK(q*) -> IK from q* + N(0, 0.1 rad) -> FK round trips, support foot alternating; the
// same seeded q* and starts for every method.
RoundTripStats RoundTrips(ni::IkMethod method, const ni::IkOptions& options) {
  auto rng = SeededRng(120);
  std::normal_distribution<double> noise(0.0, 0.1);
  ni::FootToFootIk ik;
  RoundTripStats stats;
  constexpr int kTrips = 10000;
  for (int n = 0; n < kTrips; ++n) {
    const Foot support = n % 2 == 0 ? Foot::kLeft : Foot::kRight;
    const LegAngles q_star = RandomAnglesWithinLimits(rng);
    LegAngles q0 = q_star;
    for (int i = 0; i < naowalk::kLegJointCount; ++i) {
      q0(i) += noise(rng);
    }
    q0(6) = q0(0);
    const nk::FootToFootPoses target = nk::FootToFootFk(support, q_star);
    const ni::IkResult result =
        ik.Solve(support, target.X_S_torso, target.X_S_swing, q0, method, options);
    stats.iterations += result.iterations;
    if (!result.q.allFinite() || !std::isfinite(result.residual)) {
      ++stats.non_finite;
      continue;
    }
    stats.outside_limits += WithinLimits(result.q) ? 0 : 1;
    stats.unequal_hip_yaw_pitch += result.q(0) == result.q(6) ? 0 : 1;
    const auto [position_error, rotation_error] = PoseErrors(support, result.q, target);
    stats.successes += position_error < 1e-8 && rotation_error < 1e-8 ? 1 : 0;
  }
  std::printf("ik round trips %s%s: success %.2f %%, mean iterations %.1f\n", ni::ToString(method),
              method == ni::IkMethod::kLevenbergMarquardt && !options.respect_joint_limits
                  ? " (joint limits off)"
                  : "",
              100.0 * stats.successes / kTrips, static_cast<double>(stats.iterations) / kTrips);
  return stats;
}

}  // namespace

TEST_CASE("Levenberg-Marquardt round trips: >= 99 % within 1e-8 m and rad, inside limits", "[ik]") {
  const RoundTripStats stats = RoundTrips(ni::IkMethod::kLevenbergMarquardt, ni::IkOptions{});
  REQUIRE(stats.successes >= 9900);
  REQUIRE(stats.outside_limits == 0);
  REQUIRE(stats.unequal_hip_yaw_pitch == 0);
  REQUIRE(stats.non_finite == 0);
}

TEST_CASE("Levenberg-Marquardt round trips without joint limits", "[ik]") {
  ni::IkOptions options;
  options.respect_joint_limits = false;
  const RoundTripStats stats = RoundTrips(ni::IkMethod::kLevenbergMarquardt, options);
  REQUIRE(stats.successes >= 9900);
  REQUIRE(stats.non_finite == 0);
}

TEST_CASE("Newton-Raphson round trips", "[ik]") {
  const RoundTripStats stats = RoundTrips(ni::IkMethod::kNewtonRaphson, ni::IkOptions{});
  REQUIRE(stats.successes >= 9900);
  REQUIRE(stats.unequal_hip_yaw_pitch == 0);
  REQUIRE(stats.non_finite == 0);
}

// [slow]: 17 s here, five minutes under the sanitizers; its code paths are the other methods'.
TEST_CASE("Gradient descent round trips", "[ik][slow]") {
  const RoundTripStats stats = RoundTrips(ni::IkMethod::kGradientDescent, ni::IkOptions{});
  // The paper's finding (§3.3.3): far slower than LM and NR; it still never produces NaN.
  REQUIRE(stats.successes > 0);
  REQUIRE(stats.non_finite == 0);
}

TEST_CASE("Straight legs: LM converges, NR returns a status and no NaN", "[ik]") {
  ni::FootToFootIk ik;
  const ni::IkOptions options;
  LegAngles bent = LegAngles::Zero();
  for (const int offset : {0, 6}) {
    bent(offset + naowalk::kHipPitch) = -0.4;
    bent(offset + naowalk::kKneePitch) = 0.8;
    bent(offset + naowalk::kAnklePitch) = -0.4;
  }
  for (const Foot support : {Foot::kLeft, Foot::kRight}) {
    INFO(naowalk::Name(support) << " support");
    // From the singular zero pose to a bent-knee target.
    const nk::FootToFootPoses bent_target = nk::FootToFootFk(support, bent);
    const ni::IkResult from_straight =
        ik.Solve(support, bent_target.X_S_torso, bent_target.X_S_swing, LegAngles::Zero(),
                 ni::IkMethod::kLevenbergMarquardt, options);
    REQUIRE(from_straight.status == ni::IkStatus::kConverged);
    REQUIRE(PoseErrors(support, from_straight.q, bent_target).first < 1e-8);
    // To the singular straight-leg target from bent knees.
    const nk::FootToFootPoses straight_target = nk::FootToFootFk(support, LegAngles::Zero());
    const ni::IkResult to_straight =
        ik.Solve(support, straight_target.X_S_torso, straight_target.X_S_swing, bent,
                 ni::IkMethod::kLevenbergMarquardt, options);
    REQUIRE(to_straight.status == ni::IkStatus::kConverged);
    const auto [position_error, rotation_error] =
        PoseErrors(support, to_straight.q, straight_target);
    REQUIRE(position_error < 1e-8);
    REQUIRE(rotation_error < 1e-8);

    const ni::IkResult nr_from_straight =
        ik.Solve(support, bent_target.X_S_torso, bent_target.X_S_swing, LegAngles::Zero(),
                 ni::IkMethod::kNewtonRaphson, options);
    REQUIRE(nr_from_straight.status == ni::IkStatus::kSingular);
    REQUIRE(nr_from_straight.q.allFinite());
    REQUIRE(std::isfinite(nr_from_straight.residual));
    const ni::IkResult nr_to_straight =
        ik.Solve(support, straight_target.X_S_torso, straight_target.X_S_swing, bent,
                 ni::IkMethod::kNewtonRaphson, options);
    REQUIRE(nr_to_straight.q.allFinite());
    REQUIRE(std::isfinite(nr_to_straight.residual));
  }
}

TEST_CASE("Along the default LIPM walk at 50 Hz, warm-started, LM converges on every sample",
          "[ik]") {
  // Two warm-started sequences over the whole walk: the paper's LM (joint limits off) and LM with
  // the NAO limits. Every later sample starts from the sequence's previous solution and the chain
  // switches with the plan's support foot. Targets: eq. 81 positions, upright torso and level
  // feet (eq. 80).
  const naowalk::lipm::WalkPlan plan{naowalk::lipm::WalkParams{}};
  ni::FootToFootIk ik;
  ni::IkOptions free_options;
  free_options.respect_joint_limits = false;
  const ni::IkOptions limited_options;
  LegAngles q_free = LegAngles::Zero();  // start: bent knees
  for (const int offset : {0, 6}) {
    q_free(offset + naowalk::kHipPitch) = -0.4;
    q_free(offset + naowalk::kKneePitch) = 0.8;
    q_free(offset + naowalk::kAnklePitch) = -0.4;
  }
  LegAngles q_limited = q_free;
  const nk::JointLimits& limits = nk::LegJointLimits();
  const int samples = static_cast<int>(std::floor(plan.Duration() / 0.02)) + 1;
  int support_changes = 0;
  int inside_limits = 0;
  double worst_excess = 0.0;
  Foot previous_support = plan.Sample(0.0).support;
  for (int n = 0; n < samples; ++n) {
    const naowalk::lipm::WalkSample w = plan.Sample(0.02 * n);
    INFO("t = " << w.t << " s, step " << w.step);
    nk::FootToFootPoses target;
    target.X_S_torso = Iso3(Eigen::Translation3d(w.p_S_torso));
    target.X_S_swing = Iso3(Eigen::Translation3d(w.p_S_swing));
    const auto lm = ni::IkMethod::kLevenbergMarquardt;
    const ni::IkResult free_result =
        ik.Solve(w.support, target.X_S_torso, target.X_S_swing, q_free, lm, free_options);
    REQUIRE(free_result.status == ni::IkStatus::kConverged);
    const auto [position_error, rotation_error] = PoseErrors(w.support, free_result.q, target);
    REQUIRE(position_error < 1e-8);
    REQUIRE(rotation_error < 1e-8);
    // With limits: converged exactly where the free solution lies inside the limits, otherwise
    // the closest angles inside them, reported as a local minimum.
    const ni::IkResult limited_result =
        ik.Solve(w.support, target.X_S_torso, target.X_S_swing, q_limited, lm, limited_options);
    REQUIRE(WithinLimits(limited_result.q));
    const bool free_inside = WithinLimits(free_result.q);
    REQUIRE((limited_result.status == ni::IkStatus::kConverged) == free_inside);
    if (!free_inside) {
      REQUIRE(limited_result.status == ni::IkStatus::kLocalMinimum);
    }
    inside_limits += free_inside ? 1 : 0;
    worst_excess = std::max(worst_excess, std::max((free_result.q - limits.upper).maxCoeff(),
                                                   (limits.lower - free_result.q).maxCoeff()));
    support_changes += w.support != previous_support ? 1 : 0;
    previous_support = w.support;
    q_free = free_result.q;
    q_limited = limited_result.q;
  }
  REQUIRE(support_changes == plan.StepCount() - 1);
  std::printf(
      "ik along the default LIPM walk: %d samples, LM converged on all; %d reachable inside the "
      "joint limits (the others exceed one by up to %.2f deg)\n",
      samples, inside_limits, worst_excess * 180.0 / std::numbers::pi);
}

TEST_CASE("LM with joint limits clamps a start outside them and stays inside", "[ik]") {
  ni::FootToFootIk ik;
  const nk::FootToFootPoses target = nk::FootToFootFk(Foot::kLeft, LegAngles::Zero());
  LegAngles q0 = LegAngles::Constant(3.0);  // far outside every limit
  const ni::IkResult result = ik.Solve(Foot::kLeft, target.X_S_torso, target.X_S_swing, q0,
                                       ni::IkMethod::kLevenbergMarquardt, ni::IkOptions{});
  REQUIRE(WithinLimits(result.q));
  ni::IkOptions no_limits;
  no_limits.respect_joint_limits = false;
  const ni::IkResult free_result = ik.Solve(Foot::kLeft, target.X_S_torso, target.X_S_swing, q0,
                                            ni::IkMethod::kLevenbergMarquardt, no_limits);
  REQUIRE_FALSE(WithinLimits(free_result.q));
}

TEST_CASE("FootToFootIk::Solve does not allocate", "[ik]") {
  ni::FootToFootIk ik;
  auto rng = SeededRng(121);
  const LegAngles q_star = RandomAnglesWithinLimits(rng);
  const nk::FootToFootPoses target = nk::FootToFootFk(Foot::kRight, q_star);
  for (const ni::IkMethod method : {ni::IkMethod::kNewtonRaphson, ni::IkMethod::kLevenbergMarquardt,
                                    ni::IkMethod::kGradientDescent}) {
    const ni::IkOptions options;
    const long before = naowalk::testing::AllocationCount();
    const ni::IkResult result = ik.Solve(Foot::kRight, target.X_S_torso, target.X_S_swing,
                                         q_star + LegAngles::Constant(0.05), method, options);
    REQUIRE(naowalk::testing::AllocationCount() == before);
    REQUIRE(result.q.allFinite());
  }
}

TEST_CASE("FootToFootIk::Solve rejects non-finite inputs and non-rotations", "[ik]") {
  ni::FootToFootIk ik;
  const ni::IkOptions options;
  const auto lm = ni::IkMethod::kLevenbergMarquardt;
  Iso3 bad = Iso3::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_AS(ik.Solve(Foot::kLeft, bad, Iso3::Identity(), LegAngles::Zero(), lm, options),
                    naowalk::InputError);
  Iso3 scaled = Iso3::Identity();
  scaled.linear() *= 1.1;
  REQUIRE_THROWS_AS(ik.Solve(Foot::kLeft, Iso3::Identity(), scaled, LegAngles::Zero(), lm, options),
                    naowalk::InputError);
  Iso3 mirrored = Iso3::Identity();
  mirrored.linear()(1, 1) = -1.0;
  REQUIRE_THROWS_AS(
      ik.Solve(Foot::kLeft, Iso3::Identity(), mirrored, LegAngles::Zero(), lm, options),
      naowalk::InputError);
  LegAngles q_bad = LegAngles::Zero();
  q_bad(3) = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_AS(ik.Solve(Foot::kLeft, Iso3::Identity(), Iso3::Identity(), q_bad, lm, options),
                    naowalk::InputError);
}

TEST_CASE("Task weights: a low swing-orientation weight keeps positions exact where limits bind",
          "[ik]") {
  // A limit-blocked sample of the default walk (mid single support of the first step): the swing
  // AnkleRoll limit makes the level swing foot unreachable.
  const naowalk::lipm::WalkPlan plan{naowalk::lipm::WalkParams{}};
  const naowalk::lipm::WalkSample w = plan.Sample(0.75);
  nk::FootToFootPoses target;
  target.X_S_torso = Iso3(Eigen::Translation3d(w.p_S_torso));
  target.X_S_swing = Iso3(Eigen::Translation3d(w.p_S_swing));
  LegAngles q0 = LegAngles::Zero();
  for (const int offset : {0, 6}) {
    q0(offset + naowalk::kHipPitch) = -0.4;
    q0(offset + naowalk::kKneePitch) = 0.8;
    q0(offset + naowalk::kAnklePitch) = -0.4;
  }
  ni::FootToFootIk ik;
  const auto lm = ni::IkMethod::kLevenbergMarquardt;
  const ni::IkOptions even;
  ni::IkOptions tilt;
  tilt.weights.swing_orientation = 0.05;
  const ni::IkResult even_result =
      ik.Solve(w.support, target.X_S_torso, target.X_S_swing, q0, lm, even);
  const ni::IkResult tilt_result =
      ik.Solve(w.support, target.X_S_torso, target.X_S_swing, q0, lm, tilt);
  REQUIRE(even_result.status == ni::IkStatus::kLocalMinimum);  // blocked by a limit
  REQUIRE(WithinLimits(tilt_result.q));
  const auto [even_position, even_rotation] = PoseErrors(w.support, even_result.q, target);
  const auto [tilt_position, tilt_rotation] = PoseErrors(w.support, tilt_result.q, target);
  CHECK(even_position > 1e-3);  // equal weights give up millimetres of position
  CHECK(tilt_position < even_position / 5.0);
  CHECK(tilt_rotation > even_rotation);  // ... and the lifted foot tilts instead
  CHECK(tilt_rotation < 0.21);

  ni::IkOptions bad;
  bad.weights.torso_position = 0.0;
  REQUIRE_THROWS_WITH(ik.Solve(w.support, target.X_S_torso, target.X_S_swing, q0, lm, bad),
                      Catch::Contains("IK row weights must be finite and > 0"));
}
