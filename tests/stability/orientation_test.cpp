#include "naowalk/stability/orientation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "exact_grid.hpp"
#include "test_support.hpp"

using naowalk::Vec2;
using naowalk::stability::Orientation;
using naowalk::testing::FromGrid;
using naowalk::testing::GridOrientation;
using naowalk::testing::GridPoint;
using naowalk::testing::RandomGridIndex;

namespace {

// The plain floating-point determinant, for showing that the cases below are hard.
int NaiveOrientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double det = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

}  // namespace

TEST_CASE("Orientation gives the sign of a counter-clockwise turn", "[stability]") {
  const Vec2 a(0.0, 0.0), b(1.0, 0.0), c(0.0, 1.0);
  CHECK(Orientation(a, b, c) == 1);
  CHECK(Orientation(a, c, b) == -1);
  CHECK(Orientation(a, b, Vec2(2.0, 0.0)) == 0);
  CHECK(Orientation(a, a, c) == 0);
  CHECK(Orientation(b, b, b) == 0);
}

TEST_CASE("Orientation is exact on nearly collinear grid points", "[stability]") {
  auto rng = naowalk::testing::SeededRng(51);
  int collinear = 0;
  int naive_wrong = 0;
  int mismatches = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const GridPoint a{RandomGridIndex(rng, 0.2), RandomGridIndex(rng, 0.2)};
    const GridPoint d{RandomGridIndex(rng, 0.25), RandomGridIndex(rng, 0.25)};
    // b and c on the line through a with direction d (exactly), then nudged by 0 or 1 grid unit.
    const std::int64_t j = std::uniform_int_distribution<std::int64_t>(1, 3)(rng);
    const std::int64_t k = std::uniform_int_distribution<std::int64_t>(-3, 3)(rng);
    const auto nudge = [&rng] { return std::uniform_int_distribution<std::int64_t>(-1, 1)(rng); };
    const GridPoint b{a.x + j * d.x, a.y + j * d.y};
    const GridPoint c{a.x + k * d.x + nudge(), a.y + k * d.y + nudge()};
    const int expected = GridOrientation(a, b, c);
    const Vec2 pa = FromGrid(a), pb = FromGrid(b), pc = FromGrid(c);
    if (Orientation(pa, pb, pc) != expected) ++mismatches;
    if (NaiveOrientation(pa, pb, pc) != expected) ++naive_wrong;
    if (expected == 0) ++collinear;
  }
  CHECK(mismatches == 0);
  // The set is hard: many exact collinear triples and many the plain determinant gets wrong.
  CHECK(collinear > 1000);
  CHECK(naive_wrong > 1000);
  INFO("collinear " << collinear << ", naive wrong " << naive_wrong);
}

TEST_CASE("Orientation is exact for ulp perturbations near a far line", "[stability]") {
  // p = (0.5 + i ulp, 0.5 + j ulp) against the line through (12, 12) and (24, 24): the exact sign
  // is sign(j - i) in the 2^-53 fixed point of these coordinates.
  const Vec2 q(12.0, 12.0), r(24.0, 24.0);
  const double ulp = std::ldexp(1.0, -53);
  int naive_wrong = 0;
  int mismatches = 0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const Vec2 p(0.5 + i * ulp, 0.5 + j * ulp);
      const int expected = (j > i) ? 1 : (j < i ? -1 : 0);
      if (Orientation(p, q, r) != expected) ++mismatches;
      if (NaiveOrientation(p, q, r) != expected) ++naive_wrong;
    }
  }
  CHECK(mismatches == 0);
  CHECK(naive_wrong > 0);
}

TEST_CASE("Orientation is consistent under permutation of arbitrary doubles", "[stability]") {
  auto rng = naowalk::testing::SeededRng(52);
  int inconsistent = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 a(naowalk::testing::Uniform(rng, -1, 1), naowalk::testing::Uniform(rng, -1, 1));
    const Vec2 b(naowalk::testing::Uniform(rng, -1, 1), naowalk::testing::Uniform(rng, -1, 1));
    // c on the rounded line a + t (b - a): exactly collinear only by chance.
    const double t = naowalk::testing::Uniform(rng, -2, 3);
    const Vec2 c = a + t * (b - a);
    const int o = Orientation(a, b, c);
    if (Orientation(b, c, a) != o || Orientation(c, a, b) != o || Orientation(b, a, c) != -o ||
        Orientation(a, c, b) != -o || Orientation(c, b, a) != -o) {
      ++inconsistent;
    }
  }
  CHECK(inconsistent == 0);
}
