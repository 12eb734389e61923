#include "naowalk/control/plan_check.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

using naowalk::lipm::WalkParams;
using naowalk::lipm::WalkPlan;

TEST_CASE("The default plan is reachable and starts in pose B", "[control]") {
  const WalkParams params;
  const WalkPlan plan(params);
  const auto check = naowalk::control::CheckPlan(plan, {});
  REQUIRE(check.reachable);
  REQUIRE_NOTHROW(naowalk::control::RequireReachable(check, params));
  // Pose B: the start pose reaches the plan's t = 0 sample, and both HipYawPitch are one motor.
  const auto sample = plan.Sample(0.0);
  const auto fk = naowalk::kinematics::FootToFootFk(sample.support, check.q_start);
  CHECK((fk.X_S_torso.translation() - sample.p_S_torso).norm() < 1e-6);
  CHECK((fk.X_S_swing.translation() - sample.p_S_swing).norm() < 1e-6);
  CHECK(check.q_start[naowalk::kHipYawPitch] == check.q_start[6 + naowalk::kHipYawPitch]);
  const auto& limits = naowalk::kinematics::LegJointLimits();
  CHECK((check.q_start.array() >= limits.lower.array()).all());
  CHECK((check.q_start.array() <= limits.upper.array()).all());
}

TEST_CASE("A torso too high for the legs is unreachable, with a message", "[control]") {
  WalkParams params;
  params.zc = 0.34;  // the legs are 0.333 m long when straight
  const WalkPlan plan(params);
  const auto check = naowalk::control::CheckPlan(plan, {});
  REQUIRE_FALSE(check.reachable);
  CHECK(check.first_unreachable_t == 0.0);
  REQUIRE_THROWS_WITH(naowalk::control::RequireReachable(check, params),
                      Catch::Contains("unreachable") && Catch::Contains("t = 0 s") &&
                          Catch::Contains("zc = 0.34 m"));
}
