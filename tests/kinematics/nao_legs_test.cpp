#include "naowalk/kinematics/nao_legs.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Foot;
using naowalk::Iso3;
using naowalk::LegAngles;
using naowalk::Mat3;
using naowalk::Vec3;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

namespace {

// The leg built from the V5 URDF joint origins and axes (urdf/README.md), independent of the DH
// tables: Rodrigues rotations about the URDF axes, origins as translations.
Iso3 UrdfSolePose(Foot foot, const nk::LegVector& q) {
  const double side = foot == Foot::kLeft ? 1.0 : -1.0;
  const auto rot = [](const Vec3& axis, double angle) {
    return Iso3(Eigen::AngleAxisd(angle, axis.normalized()));
  };
  const auto trans = [](double x, double y, double z) {
    return Iso3(Eigen::Translation3d(x, y, z));
  };
  return trans(0.0, side * 0.05, -0.085) * rot(Vec3(0.0, 1.0, -side), q(0)) *
         rot(Vec3::UnitX(), q(1)) * rot(Vec3::UnitY(), q(2)) * trans(0.0, 0.0, -0.1) *
         rot(Vec3::UnitY(), q(3)) * trans(0.0, 0.0, -0.1029) * rot(Vec3::UnitY(), q(4)) *
         rot(Vec3::UnitX(), q(5)) * trans(0.0, 0.0, -naowalk::kFootHeight);
}

LegAngles RandomLegAnglesEqualHyp(std::mt19937_64& rng) {
  LegAngles q = RandomVector(rng, 12, -1.2, 1.2);
  q(6) = q(0);
  return q;
}

}  // namespace

TEST_CASE("At the zero pose each sole is at (0, +-0.050, -0.33309) m, level", "[kinematics]") {
  for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
    const Iso3 X = nk::LegSolePose(foot, nk::LegVector::Zero());
    const double y = foot == Foot::kLeft ? 0.050 : -0.050;
    REQUIRE(MaxAbsDiff(X.translation(), Vec3(0.0, y, -0.33309)) < 1e-14);
    REQUIRE(MaxAbsDiff(X.linear(), Mat3::Identity()) < 1e-15);
  }
}

TEST_CASE("The DH legs equal the URDF joint chain", "[kinematics]") {
  auto rng = SeededRng(90);
  for (const Foot foot : {Foot::kLeft, Foot::kRight}) {
    for (int s = 0; s < 2000; ++s) {
      const nk::LegVector q = RandomVector(rng, 6, -1.2, 1.2);
      REQUIRE(MaxAbsDiff(nk::LegSolePose(foot, q).matrix(), UrdfSolePose(foot, q).matrix()) <
              1e-14);
    }
  }
}

TEST_CASE("Right leg mirrors left leg in the torso xz plane", "[kinematics]") {
  auto rng = SeededRng(91);
  Iso3 M = Iso3::Identity();
  M.linear().diagonal() << 1.0, -1.0, 1.0;  // reflection y -> -y
  for (int s = 0; s < 200; ++s) {
    const nk::LegVector q = RandomVector(rng, 6, -1.2, 1.2);
    nk::LegVector q_mirror = q;
    q_mirror(naowalk::kHipRoll) = -q(naowalk::kHipRoll);
    q_mirror(naowalk::kAnkleRoll) = -q(naowalk::kAnkleRoll);
    const Iso3 X_left = nk::LegSolePose(Foot::kLeft, q);
    const Iso3 X_right = nk::LegSolePose(Foot::kRight, q_mirror);
    REQUIRE(MaxAbsDiff((M * X_left * M).matrix(), X_right.matrix()) < 1e-14);
  }
}

TEST_CASE("FootToFootFk equals the foot-to-foot chain's FK", "[kinematics]") {
  auto rng = SeededRng(92);
  for (const Foot support : {Foot::kLeft, Foot::kRight}) {
    const nk::Chain& chain = nk::FootToFootChain(support);
    REQUIRE(chain.joint_count() == 16);
    REQUIRE(chain.end_effector_count() == 2);
    nk::ChainData data;
    for (int s = 0; s < 1000; ++s) {
      const LegAngles q = RandomLegAnglesEqualHyp(rng);
      const nk::FootToFootPoses poses = nk::FootToFootFk(support, q);
      nk::ForwardKinematics(chain, nk::ToFootToFootVector(support, q), data);
      REQUIRE(MaxAbsDiff(nk::EndEffectorPose(chain, data, nk::kTorsoEndEffector).matrix(),
                         poses.X_S_torso.matrix()) < 1e-12);
      REQUIRE(MaxAbsDiff(nk::EndEffectorPose(chain, data, nk::kSwingSoleEndEffector).matrix(),
                         poses.X_S_swing.matrix()) < 1e-12);
    }
  }
}

TEST_CASE("At the zero pose the swing sole is 0.1 m beside the support sole", "[kinematics]") {
  const nk::FootToFootPoses left = nk::FootToFootFk(Foot::kLeft, LegAngles::Zero());
  REQUIRE(MaxAbsDiff(left.X_S_swing.translation(), Vec3(0.0, -0.1, 0.0)) < 1e-14);
  REQUIRE(MaxAbsDiff(left.X_S_torso.translation(), Vec3(0.0, -0.05, 0.33309)) < 1e-14);
  const nk::FootToFootPoses right = nk::FootToFootFk(Foot::kRight, LegAngles::Zero());
  REQUIRE(MaxAbsDiff(right.X_S_swing.translation(), Vec3(0.0, 0.1, 0.0)) < 1e-14);
}

TEST_CASE("Foot-to-foot variables map to every leg joint once, HipYawPitch shared",
          "[kinematics]") {
  for (const Foot support : {Foot::kLeft, Foot::kRight}) {
    std::set<int> seen;
    for (int k = 0; k < nk::kFootToFootVariableCount; ++k) {
      seen.insert(nk::FootToFootLegIndex(support, k));
    }
    REQUIRE(seen.size() == 11);
    REQUIRE(seen.count(naowalk::LegOffset(naowalk::Other(support)) + naowalk::kHipYawPitch) == 0);
    REQUIRE(nk::FootToFootLegIndex(support, 0) ==
            naowalk::LegOffset(support) + naowalk::kAnkleRoll);
    REQUIRE_THROWS_AS(nk::FootToFootLegIndex(support, 11), naowalk::InputError);

    auto rng = SeededRng(93);
    LegAngles q = RandomVector(rng, 12, -1.0, 1.0);
    const nk::FootToFootVector x = nk::ToFootToFootVector(support, q);
    REQUIRE(x(5) == Approx(0.5 * (q(0) + q(6))));
    const LegAngles back = nk::ToLegAngles(support, x);
    REQUIRE(back(0) == x(5));
    REQUIRE(back(6) == x(5));
    q(0) = q(6) = x(5);
    REQUIRE(MaxAbsDiff(back, q) == 0.0);
  }
}

TEST_CASE("Leg joint limits are ordered, mirrored and contain the zero pose", "[kinematics]") {
  const nk::JointLimits& limits = nk::LegJointLimits();
  REQUIRE((limits.lower.array() < 0.0).all());
  REQUIRE((limits.upper.array() > 0.0).all());
  REQUIRE((limits.max_velocity.array() > 4.0).all());
  const int r = naowalk::LegOffset(Foot::kRight);
  for (const int roll : {naowalk::kHipRoll, naowalk::kAnkleRoll}) {
    REQUIRE(limits.lower(r + roll) == -limits.upper(roll));
    REQUIRE(limits.upper(r + roll) == -limits.lower(roll));
  }
  REQUIRE(limits.lower(naowalk::kHipYawPitch) == limits.lower(r + naowalk::kHipYawPitch));
  REQUIRE(limits.upper(naowalk::kHipYawPitch) == limits.upper(r + naowalk::kHipYawPitch));
  REQUIRE(limits.lower(naowalk::kKneePitch) == Approx(-5.29 * M_PI / 180.0).epsilon(1e-3));
}
