#include "naowalk/ik/small_ldlt.hpp"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "test_support.hpp"

using naowalk::testing::SeededRng;
using naowalk::testing::Uniform;

TEST_CASE("LdltSolveInPlace solves symmetric positive definite systems", "[ik]") {
  auto rng = SeededRng(100);
  for (int n = 0; n < 200; ++n) {
    Eigen::Matrix<double, 14, 11> J;
    for (int i = 0; i < J.size(); ++i) {
      J(i) = Uniform(rng, -1.0, 1.0);
    }
    Eigen::Matrix<double, 11, 11> A = J.transpose() * J;
    A.diagonal().array() += Uniform(rng, 1e-8, 1.0);
    Eigen::Matrix<double, 11, 1> b;
    for (int i = 0; i < 11; ++i) {
      b(i) = Uniform(rng, -1.0, 1.0);
    }
    const Eigen::Matrix<double, 11, 11> A_full = A;
    Eigen::Matrix<double, 11, 11> A_lower = A;
    A_lower.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);  // must not be read
    Eigen::Matrix<double, 11, 1> x = b;
    REQUIRE(naowalk::ik::detail::LdltSolveInPlace<11>(A_lower, x));
    const Eigen::Matrix<double, 11, 1> expected = A_full.llt().solve(b);
    REQUIRE((x - expected).norm() <= 1e-9 * expected.norm());
  }
}

TEST_CASE("LdltSolveInPlace reports a matrix that is not positive definite", "[ik]") {
  Eigen::Matrix<double, 3, 3> A;
  A << 1.0, 0.0, 0.0,  //
      2.0, 1.0, 0.0,   //
      0.0, 0.0, 1.0;   // lower triangle of [1 2 0; 2 1 0; 0 0 1], eigenvalue -1
  Eigen::Matrix<double, 3, 1> b(1.0, 1.0, 1.0);
  REQUIRE_FALSE(naowalk::ik::detail::LdltSolveInPlace<3>(A, b));
}
