#include "naowalk/sim/compliant_sole.hpp"

#include <catch2/catch.hpp>
#include <numeric>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {
namespace {

Vec2 Pad(Foot foot, int k) {
  const auto& p = kFsrPositionsInSole[static_cast<std::size_t>(FsrOffset(foot) + k)];
  return {p[0], p[1]};
}

double Sum(const std::array<double, kFsrPerFoot>& f) {
  return std::accumulate(f.begin(), f.end(), 0.0);
}

// Eq. 82 over the 4 pads of the foot, m.
Vec2 PadCop(Foot foot, const std::array<double, kFsrPerFoot>& f) {
  Vec2 m = Vec2::Zero();
  for (int k = 0; k < kFsrPerFoot; ++k) m += f[static_cast<std::size_t>(k)] * Pad(foot, k);
  return m / Sum(f);
}

TEST_CASE("the layer carries the foot's force at its centre of pressure", "[sim]") {
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    CompliantSole sole(foot, SoleOptions{});
    for (const Vec2& cop :
         {Vec2(0.02, 0.0), Vec2(0.09, 0.02), Vec2(-0.04, -0.03), Vec2(0.1, 0.0)}) {
      sole.PadForces(26.0, cop);
      CHECK(sole.LayerForce() == Approx(26.0).epsilon(1e-8));
      CHECK((sole.LayerCop() - cop).norm() < 1e-8);
    }
  }
}

TEST_CASE("each pad reads the pressure integrated over its own area", "[sim]") {
  const SoleOptions options;
  CompliantSole sole(Foot::kLeft, options);
  const auto pads = sole.PadForces(30.0, Vec2(0.03, 0.004));
  for (int k = 0; k < kFsrPerFoot; ++k) {
    // An independent, finer integration of the pressure field over the pad's square.
    const int n = 40;
    const double h = options.pad_size / n;
    double integral = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec2 p = Pad(Foot::kLeft, k) + Vec2(-0.5 * options.pad_size + (i + 0.5) * h,
                                                  -0.5 * options.pad_size + (j + 0.5) * h);
        integral += sole.Pressure(p) * h * h;
      }
    }
    CHECK(pads[static_cast<std::size_t>(k)] == Approx(integral).epsilon(1e-9));
    CHECK(pads[static_cast<std::size_t>(k)] > 0.0);
  }
}

TEST_CASE("the pads carry nearly all of a load inside them, and less of one beyond them", "[sim]") {
  CompliantSole sole(Foot::kRight, SoleOptions{});
  const double inside = Sum(sole.PadForces(25.0, Vec2(0.02, -0.005)));
  CHECK(inside > 0.9 * 25.0);
  CHECK(inside < 25.0);
  // Towards the toe, 2.5 cm beyond the front pads: the rim carries what no sensor feels, and
  // the sensors' CoP cannot follow the load: it stays at the front pads.
  const auto toe = sole.PadForces(25.0, Vec2(0.095, 0.0));
  CHECK(Sum(toe) < 0.8 * 25.0);
  CHECK(Sum(toe) > 0.0);
  const Vec2 seen = PadCop(Foot::kRight, toe);
  CHECK(seen.x() < 0.0703 + 1e-6);
  CHECK(0.095 - seen.x() > 0.02);
  // On the very toe the foot rests on the rim alone: no pad is pressed.
  CHECK(Sum(sole.PadForces(25.0, Vec2(0.108, 0.0))) == 0.0);
  // Inside the pads the sensors' CoP is close to the load's, but not on it.
  const Vec2 cop(0.02, -0.005);
  const double error = (PadCop(Foot::kRight, sole.PadForces(25.0, cop)) - cop).norm();
  CHECK(error > 1e-5);
  CHECK(error < 0.01);
}

TEST_CASE("pad forces scale with the load and vanish without it", "[sim]") {
  CompliantSole sole(Foot::kLeft, SoleOptions{});
  const auto one = sole.PadForces(10.0, Vec2(0.05, 0.01));
  const auto two = sole.PadForces(20.0, Vec2(0.05, 0.01));
  for (int k = 0; k < kFsrPerFoot; ++k) {
    CHECK(two[static_cast<std::size_t>(k)] == Approx(2.0 * one[static_cast<std::size_t>(k)]));
  }
  CHECK(Sum(sole.PadForces(0.0, Vec2(0.05, 0.01))) == 0.0);
  CHECK_THROWS_AS(sole.PadForces(-1.0, Vec2::Zero()), InputError);
}

TEST_CASE("bad sole options are refused by name", "[sim]") {
  SoleOptions options;
  options.pad_share = 1.0;
  CHECK_THROWS_WITH(CompliantSole(Foot::kLeft, options), Catch::Contains("sole pad_share"));
  options = SoleOptions{};
  options.pad_size = 0.0;
  CHECK_THROWS_WITH(CompliantSole(Foot::kLeft, options), Catch::Contains("sole pad_size"));
}

}  // namespace
}  // namespace naowalk::sim
