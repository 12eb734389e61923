#include "naowalk/ik/leg_ik.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "allocation_counter.hpp"
#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace nk = naowalk::kinematics;
namespace ni = naowalk::ik;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::testing::RotationAngle;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

TEST_CASE("Single-leg round trips converge inside the joint limits", "[ik]") {
  auto rng = SeededRng(130);
  std::normal_distribution<double> noise(0.0, 0.1);
  const nk::JointLimits& limits = nk::LegJointLimits();
  ni::LegIk ik;
  int successes = 0;
  constexpr int kTrips = 2000;
  for (int n = 0; n < kTrips; ++n) {
    const Foot foot = n % 2 == 0 ? Foot::kLeft : Foot::kRight;
    const auto lower = limits.lower.segment<6>(naowalk::LegOffset(foot));
    const auto upper = limits.upper.segment<6>(naowalk::LegOffset(foot));
    nk::LegVector q_star;
    nk::LegVector q0;
    for (int i = 0; i < 6; ++i) {
      q_star(i) = Uniform(rng, lower(i), upper(i));
      q0(i) = q_star(i) + noise(rng);
    }
    const Iso3 target = nk::LegSolePose(foot, q_star);
    const ni::LegIkResult result =
        ik.Solve(foot, target, q0, ni::IkMethod::kLevenbergMarquardt, ni::IkOptions{});
    REQUIRE((result.q.array() >= lower.array()).all());
    REQUIRE((result.q.array() <= upper.array()).all());
    const Iso3 reached = nk::LegSolePose(foot, result.q);
    successes += (reached.translation() - target.translation()).norm() < 1e-8 &&
                         RotationAngle(reached.linear(), target.linear()) < 1e-8
                     ? 1
                     : 0;
  }
  REQUIRE(successes >= 0.99 * kTrips);
}

TEST_CASE("LegIk::Solve does not allocate and reports its outcome", "[ik]") {
  ni::LegIk ik;
  nk::LegVector q_star;
  q_star << 0.1, 0.05, -0.4, 0.8, -0.4, -0.05;
  const Iso3 target = nk::LegSolePose(Foot::kLeft, q_star);
  const long before = naowalk::testing::AllocationCount();
  const ni::LegIkResult result =
      ik.Solve(Foot::kLeft, target, q_star + nk::LegVector::Constant(0.02),
               ni::IkMethod::kNewtonRaphson, ni::IkOptions{});
  REQUIRE(naowalk::testing::AllocationCount() == before);
  REQUIRE(result.status == ni::IkStatus::kConverged);
  REQUIRE(result.residual < 1e-10);
  REQUIRE((result.q - q_star).cwiseAbs().maxCoeff() < 1e-8);
}
