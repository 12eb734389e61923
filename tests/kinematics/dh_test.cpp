#include "naowalk/kinematics/dh.hpp"

#include <catch2/catch.hpp>

#include "test_support.hpp"

namespace nk = naowalk::kinematics;
using naowalk::Iso3;
using naowalk::Vec3;
using naowalk::testing::MaxAbsDiff;
using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

TEST_CASE("DhTransform is RotX(alpha) TransX(a) RotZ(theta) TransZ(d) (eq. 52)", "[kinematics]") {
  auto rng = SeededRng(1);
  for (int n = 0; n < 200; ++n) {
    const double a = Uniform(rng, -0.2, 0.2);
    const double alpha = Uniform(rng, -4.0, 4.0);
    const double d = Uniform(rng, -0.2, 0.2);
    const double theta = Uniform(rng, -4.0, 4.0);
    const Iso3 expected =
        Eigen::AngleAxisd(alpha, Vec3::UnitX()) * Eigen::Translation3d(a, 0.0, 0.0) *
        Eigen::AngleAxisd(theta, Vec3::UnitZ()) * Eigen::Translation3d(0.0, 0.0, d);
    const Iso3 T = nk::DhTransform(a, alpha, d, theta);
    REQUIRE(MaxAbsDiff(T.matrix(), expected.matrix()) < 1e-15);
  }
}

TEST_CASE("DhTransform of a joint variable adds the theta offset", "[kinematics]") {
  const nk::DhParameters dh{-0.1, 0.3, 0.05, -0.7};
  const Iso3 T = nk::DhTransform(dh, 0.4);
  REQUIRE(MaxAbsDiff(T.matrix(), nk::DhTransform(-0.1, 0.3, 0.05, -0.3).matrix()) < 1e-15);
  REQUIRE(MaxAbsDiff(T.matrix(), nk::DhTransform(-0.1, 0.3, 0.05, 0.4).matrix()) > 0.1);
}
