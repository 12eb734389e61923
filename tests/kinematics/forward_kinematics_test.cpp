#include "naowalk/kinematics/forward_kinematics.hpp"

#include <catch2/catch.hpp>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/dh.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Iso3;
using naowalk::Vec4;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomPose;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

TEST_CASE("ForwardKinematics is the product of the joint transforms (eq. 53)", "[kinematics]") {
  auto rng = SeededRng(10);
  // static, revolute x3, alias of variable 1, static, revolute; end effectors after 4 and 7.
  nk::Chain chain;
  const Iso3 S0 = RandomPose(rng);
  const Iso3 S1 = RandomPose(rng);
  std::vector<nk::DhParameters> dh;
  for (int i = 0; i < 5; ++i) {
    dh.push_back({Uniform(rng, -0.2, 0.2), Uniform(rng, -3, 3), Uniform(rng, -0.2, 0.2),
                  Uniform(rng, -3, 3)});
  }
  chain.AddStatic(S0);
  chain.AddRevolute(dh[0]);
  chain.AddRevolute(dh[1]);
  chain.AddRevolute(dh[2]);
  chain.AddEndEffector();
  chain.AddAlias(dh[3], 1);
  chain.AddStatic(S1);
  chain.AddRevolute(dh[4]);
  chain.AddEndEffector();
  nk::ChainData data;
  for (int n = 0; n < 100; ++n) {
    const Eigen::VectorXd q = RandomVector(rng, 4, -3.0, 3.0);
    nk::ForwardKinematics(chain, q, data);
    const Iso3 X_first = S0 * nk::DhTransform(dh[0], q(0)) * nk::DhTransform(dh[1], q(1)) *
                         nk::DhTransform(dh[2], q(2));
    const Iso3 X_second =
        X_first * nk::DhTransform(dh[3], q(1)) * S1 * nk::DhTransform(dh[4], q(3));
    REQUIRE(MaxAbsDiff(nk::EndEffectorPose(chain, data, 0).matrix(), X_first.matrix()) < 1e-14);
    REQUIRE(MaxAbsDiff(nk::EndEffectorPose(chain, data, 1).matrix(), X_second.matrix()) < 1e-14);
  }
  REQUIRE_THROWS_AS(nk::ForwardKinematics(chain, Eigen::VectorXd::Zero(3), data),
                    naowalk::InputError);
}

TEST_CASE("An end effector before any joint is the base frame", "[kinematics]") {
  nk::Chain chain;
  chain.AddEndEffector();
  chain.AddRevolute({0.1, 0.0, 0.0, 0.0});
  nk::ChainData data;
  nk::ForwardKinematics(chain, Eigen::VectorXd::Constant(1, 0.3), data);
  REQUIRE(nk::EndEffectorPose(chain, data, 0).isApprox(Iso3::Identity(), 0.0));
}

TEST_CASE("ToPoseVector stacks position and the aligned quaternion (eq. 55)", "[kinematics]") {
  Iso3 X = Iso3::Identity();
  X.translation() << 0.1, -0.2, 0.3;
  X.linear() = Eigen::AngleAxisd(2.0, naowalk::Vec3(0, 0, 1)).toRotationMatrix();
  const nk::PoseVector p = nk::ToPoseVector(X);
  REQUIRE(MaxAbsDiff(p.head<3>(), X.translation()) == 0.0);
  REQUIRE(p(2 + 3) == Approx(std::sin(1.0)));
  REQUIRE(p(6) == Approx(std::cos(1.0)));
  const nk::PoseVector flipped = nk::ToPoseVector(X, Vec4(0, 0, 0, -1));
  REQUIRE(MaxAbsDiff(flipped.tail<4>(), -p.tail<4>()) == 0.0);
}
