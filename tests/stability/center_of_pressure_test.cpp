#include "naowalk/stability/center_of_pressure.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "naowalk/common/error.hpp"
#include "test_support.hpp"

using naowalk::Vec3;
using naowalk::stability::CenterOfPressure;
using naowalk::testing::Uniform;

TEST_CASE("CoP balances the moments of random forces", "[stability]") {
  auto rng = naowalk::testing::SeededRng(55);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<Vec3> p(8);
    std::vector<double> f(8);
    double total = 0.0;
    for (int i = 0; i < 8; ++i) {
      p[i] = Vec3(Uniform(rng, -0.1, 0.2), Uniform(rng, -0.15, 0.15), Uniform(rng, -0.01, 0.05));
      f[i] = Uniform(rng, 0.0, 30.0);
      total += f[i];
    }
    const auto cop = CenterOfPressure(p, f);
    REQUIRE(cop.total_force_N == Approx(total).epsilon(1e-14));
    // The weighted centre: sum_i F_i (x_i - x_cop) = 0.
    Vec3 moment = Vec3::Zero();
    for (int i = 0; i < 8; ++i) moment += f[i] * (p[i] - cop.p_cop);
    REQUIRE(moment.norm() < 1e-12 * total);
    // Scaling every force leaves the CoP where it is; moving every sensor moves it along.
    std::vector<double> scaled = f;
    for (double& force : scaled) force *= 3.7;
    std::vector<Vec3> moved = p;
    const Vec3 shift(0.3, -0.2, 0.1);
    for (Vec3& position : moved) position += shift;
    REQUIRE(naowalk::testing::MaxAbsDiff(CenterOfPressure(p, scaled).p_cop, cop.p_cop) < 1e-15);
    REQUIRE(naowalk::testing::MaxAbsDiff(CenterOfPressure(moved, f).p_cop, cop.p_cop + shift) <
            1e-15);
  }
}

TEST_CASE("CoP of one loaded sensor is that sensor", "[stability]") {
  const std::vector<Vec3> p = {{0.07, 0.03, 0.0}, {-0.03, -0.02, 0.0}, {0.01, 0.2, 0.0}};
  const std::vector<double> f = {0.0, 12.5, 0.0};
  const auto cop = CenterOfPressure(p, f);
  CHECK(cop.p_cop == p[1]);
  CHECK(cop.total_force_N == 12.5);
}

TEST_CASE("CoP without force is NaN with zero total", "[stability]") {
  const std::vector<Vec3> p = {{0.07, 0.03, 0.0}, {-0.03, -0.02, 0.0}};
  const std::vector<double> f = {0.0, 0.0};
  const auto cop = CenterOfPressure(p, f);
  CHECK(cop.total_force_N == 0.0);
  CHECK(std::isnan(cop.p_cop.x()));
  CHECK(std::isnan(cop.p_cop.y()));
}

TEST_CASE("CoP rejects negative or non-finite forces and mismatched sizes", "[stability]") {
  const std::vector<Vec3> p = {{0.07, 0.03, 0.0}, {-0.03, -0.02, 0.0}};
  CHECK_THROWS_AS(CenterOfPressure(p, std::vector<double>{1.0, -0.5}), naowalk::InputError);
  CHECK_THROWS_AS(CenterOfPressure(p, std::vector<double>{1.0, std::nan("")}), naowalk::InputError);
  CHECK_THROWS_AS(CenterOfPressure(p, std::vector<double>{1.0}), naowalk::InputError);
  const std::vector<Vec3> bad = {{0.07, 0.03, 0.0},
                                 {std::numeric_limits<double>::infinity(), 0, 0}};
  CHECK_THROWS_AS(CenterOfPressure(bad, std::vector<double>{1.0, 1.0}), naowalk::InputError);
}
