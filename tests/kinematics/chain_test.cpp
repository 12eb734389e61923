#include "naowalk/kinematics/chain.hpp"

#include <catch2/catch.hpp>

#include "naowalk/common/error.hpp"

namespace nk = naowalk::kinematics;
using naowalk::InputError;

TEST_CASE("Chain numbers variables by revolute joints only", "[kinematics]") {
  nk::Chain chain;
  chain.AddStatic(naowalk::Iso3::Identity());
  REQUIRE(chain.AddRevolute({0.1, 0.2, 0.3, 0.4}) == 0);
  REQUIRE(chain.AddRevolute({}) == 1);
  chain.AddAlias({}, 0);
  REQUIRE(chain.AddEndEffector() == 0);
  REQUIRE(chain.AddRevolute({}) == 2);
  REQUIRE(chain.AddEndEffector() == 1);
  REQUIRE(chain.joint_count() == 5);
  REQUIRE(chain.variable_count() == 3);
  REQUIRE(chain.end_effector_count() == 2);
  REQUIRE(chain.end_effector_joint_count(0) == 4);
  REQUIRE(chain.end_effector_joint_count(1) == 5);
  REQUIRE(chain.joint(3).type == nk::JointType::kAlias);
  REQUIRE(chain.joint(3).variable == 0);
  REQUIRE(chain.joint(1).dh.d == 0.3);
  REQUIRE(chain.joint(1).cos_alpha == Approx(std::cos(0.2)));
}

TEST_CASE("Chain rejects aliases of missing variables and overfull chains", "[kinematics]") {
  nk::Chain chain;
  REQUIRE_THROWS_AS(chain.AddAlias({}, 0), InputError);
  chain.AddRevolute({});
  REQUIRE_THROWS_AS(chain.AddAlias({}, 1), InputError);
  REQUIRE_NOTHROW(chain.AddAlias({}, 0));
  while (chain.variable_count() < nk::kMaxChainVariables) {
    chain.AddRevolute({});
  }
  REQUIRE_THROWS_AS(chain.AddRevolute({}), InputError);
  while (chain.joint_count() < nk::kMaxChainJoints) {
    chain.AddStatic(naowalk::Iso3::Identity());
  }
  REQUIRE_THROWS_AS(chain.AddStatic(naowalk::Iso3::Identity()), InputError);
  chain.AddEndEffector();
  chain.AddEndEffector();
  REQUIRE_THROWS_AS(chain.AddEndEffector(), InputError);
}
