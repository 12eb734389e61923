#include "naowalk/kinematics/dh_chain.hpp"

#include <catch2/catch.hpp>

#include "kinematics/kinematics_test_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/explicit_transforms.hpp"

namespace nk = naowalk::kinematics;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::RandomDhChain;
using naowalk::testing::RandomVector;
using naowalk::testing::SeededRng;

TEST_CASE("ToChain is static base, DH joints, static end, one end effector", "[kinematics]") {
  auto rng = SeededRng(30);
  const nk::DhChain dh = RandomDhChain(rng, 5);
  const nk::Chain chain = nk::ToChain(dh);
  REQUIRE(chain.joint_count() == 7);
  REQUIRE(chain.variable_count() == 5);
  REQUIRE(chain.end_effector_count() == 1);
  REQUIRE(chain.joint(0).type == nk::JointType::kStatic);
  REQUIRE(chain.joint(6).type == nk::JointType::kStatic);
  nk::ChainData data;
  const Eigen::VectorXd q = RandomVector(rng, 5, -3.0, 3.0);
  nk::ForwardKinematics(chain, q, data);
  REQUIRE(MaxAbsDiff(nk::EndEffectorPose(chain, data, 0).matrix(),
                     (dh.base *
                      nk::ExplicitForwardKinematics(
                          {naowalk::Iso3::Identity(), dh.joints, naowalk::Iso3::Identity()}, q) *
                      dh.end)
                         .matrix()) < 1e-13);
}

TEST_CASE("AppendDhChain makes alias joints share a variable", "[kinematics]") {
  auto rng = SeededRng(31);
  const nk::DhChain dh = RandomDhChain(rng, 3);
  nk::Chain chain;
  chain.AddRevolute({});
  const std::array<int, 3> alias_of = {0, -1, 1};
  nk::AppendDhChain(dh, alias_of, chain);
  REQUIRE(chain.variable_count() == 2);
  REQUIRE(chain.joint(2).type == nk::JointType::kAlias);
  REQUIRE(chain.joint(2).variable == 0);
  REQUIRE(chain.joint(3).variable == 1);
  REQUIRE(chain.joint(4).variable == 1);
  const std::array<int, 2> wrong_size = {-1, -1};
  REQUIRE_THROWS_AS(nk::AppendDhChain(dh, wrong_size, chain), naowalk::InputError);
}
