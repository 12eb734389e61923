#include "naowalk/model/standing_pose.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/model/urdf_kinematics.hpp"
#include "test_support.hpp"

namespace naowalk::model {
namespace {

TEST_CASE("standing pose: torso at the height above flat soles under the hips", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  for (double height : {0.26, 0.30, 0.32}) {
    const LegAngles q_legs = StandingLegAngles(model, height);
    std::vector<double> q(model.joints.size(), 0.0);
    for (int i = 0; i < kLegJointCount; ++i) {
      q[static_cast<size_t>(model.JointIndex(kLegJointNames[static_cast<size_t>(i)]))] = q_legs[i];
    }
    const std::vector<Iso3> X_T = LinkPoses(model, Iso3::Identity(), q);
    for (const char* sole : {"l_sole", "r_sole"}) {
      const Iso3& X_T_sole = X_T[static_cast<size_t>(model.LinkIndex(sole))];
      INFO(sole << " at height " << height);
      CHECK(X_T_sole.translation().z() == Approx(-height).epsilon(1e-12));
      CHECK(X_T_sole.translation().x() == Approx(0.0).margin(1e-12));
      CHECK(std::abs(X_T_sole.translation().y()) == Approx(0.05).epsilon(1e-12));
      CHECK(testing::MaxAbsDiff(X_T_sole.linear(), Mat3::Identity()) < 1e-12);
    }
    CHECK(q_legs[kKneePitch] > 0.0);  // knees bent forward
    CHECK(q_legs[kHipPitch] < 0.0);
  }
}

TEST_CASE("the DH leg model puts the standing soles at the same place", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  const LegAngles q = StandingLegAngles(model, 0.30);
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    const kinematics::LegVector q_leg = q.segment<kJointsPerLeg>(LegOffset(foot));
    const Iso3 X_torso_sole = kinematics::LegSolePose(foot, q_leg);
    const double y = foot == Foot::kLeft ? kinematics::kHipOffsetY : -kinematics::kHipOffsetY;
    CHECK(testing::MaxAbsDiff(X_torso_sole.translation(), Vec3(0, y, -0.30)) < 1e-12);
    CHECK(testing::MaxAbsDiff(X_torso_sole.linear(), Mat3::Identity()) < 1e-12);
  }
}

TEST_CASE("an unreachable height is an input error", "[model]") {
  const UrdfModel model = LoadUrdfModel("urdf/nao.urdf");
  CHECK_THROWS_WITH(StandingLegAngles(model, 0.40),
                    Catch::Contains("torso_height must be reachable"));
  CHECK_THROWS_AS(StandingLegAngles(model, 0.13), InputError);
}

}  // namespace
}  // namespace naowalk::model
