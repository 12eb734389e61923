#include "naowalk/control/pose_targets.hpp"

#include <catch2/catch.hpp>

using naowalk::control::DesiredPoses;

TEST_CASE("Desired poses: LIPM positions with upright torso and level foot (eqs. 80-81)",
          "[control]") {
  const naowalk::lipm::WalkPlan plan(naowalk::lipm::WalkParams{});
  for (double t : {0.0, 0.5, 1.7, plan.Duration() / 2.0, plan.Duration()}) {
    const naowalk::lipm::WalkSample sample = plan.Sample(t);
    const auto desired = DesiredPoses(sample);
    CHECK(desired.X_S_torso.translation().isApprox(sample.p_S_torso));
    CHECK(desired.X_S_swing.translation().isApprox(sample.p_S_swing));
    CHECK(desired.X_S_torso.linear().isIdentity(0.0));
    CHECK(desired.X_S_swing.linear().isIdentity(0.0));
  }
}
