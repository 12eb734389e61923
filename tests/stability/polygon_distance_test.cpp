#include "naowalk/stability/polygon_distance.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "naowalk/common/error.hpp"
#include "naowalk/common/nao_layout.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/orientation.hpp"
#include "test_support.hpp"

using naowalk::Vec2;
using naowalk::stability::DistanceToSegment;
using naowalk::stability::SignedDistanceToConvexPolygon;
using naowalk::testing::Uniform;

TEST_CASE("Signed distance to a square", "[stability]") {
  const double half = 0.05;
  const Vec2 centre(0.3, -0.2);
  const std::vector<Vec2> square = {centre + Vec2(-half, -half), centre + Vec2(half, -half),
                                    centre + Vec2(half, half), centre + Vec2(-half, half)};
  CHECK(SignedDistanceToConvexPolygon(centre, square) == Approx(half).margin(1e-15));
  CHECK(SignedDistanceToConvexPolygon(centre + Vec2(half, 0.01), square) ==
        Approx(0.0).margin(1e-15));
  CHECK(SignedDistanceToConvexPolygon(centre + Vec2(0.01, 0.03), square) ==
        Approx(half - 0.03).margin(1e-15));
  // Outside opposite an edge, and beyond a corner.
  CHECK(SignedDistanceToConvexPolygon(centre + Vec2(0.02, -half - 0.07), square) ==
        Approx(-0.07).margin(1e-15));
  CHECK(SignedDistanceToConvexPolygon(centre + Vec2(-half - 0.03, half + 0.04), square) ==
        Approx(-0.05).margin(1e-15));
}

TEST_CASE("Signed distance to a segment and a point is minus the distance", "[stability]") {
  const std::vector<Vec2> segment = {{0.0, 0.0}, {0.1, 0.0}};
  CHECK(SignedDistanceToConvexPolygon(Vec2(0.05, 0.0), segment) == 0.0);
  CHECK(SignedDistanceToConvexPolygon(Vec2(0.05, 0.02), segment) == Approx(-0.02));
  CHECK(SignedDistanceToConvexPolygon(Vec2(0.13, -0.04), segment) == Approx(-0.05));
  const std::vector<Vec2> point = {{0.1, 0.1}};
  CHECK(SignedDistanceToConvexPolygon(Vec2(0.13, 0.14), point) == Approx(-0.05));
  CHECK(DistanceToSegment(Vec2(0.13, 0.14), Vec2(0.1, 0.1), Vec2(0.1, 0.1)) == Approx(0.05));
}

TEST_CASE("Signed distance agrees with the nearest edge segment on random hulls", "[stability]") {
  auto rng = naowalk::testing::SeededRng(54);
  int wrong = 0, inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<Vec2> points(std::uniform_int_distribution<int>(3, 12)(rng));
    for (Vec2& p : points) p = Vec2(Uniform(rng, -0.1, 0.1), Uniform(rng, -0.1, 0.1));
    std::vector<Vec2> hull(points.size());
    hull.resize(naowalk::stability::GrahamScan(points, hull));
    if (hull.size() < 3) continue;
    for (int q = 0; q < 20; ++q) {
      const Vec2 p(Uniform(rng, -0.15, 0.15), Uniform(rng, -0.15, 0.15));
      // Reference: the distance to the nearest edge segment, signed by the exact inside test.
      double nearest = std::numeric_limits<double>::infinity();
      bool is_inside = true;
      for (std::size_t i = 0; i < hull.size(); ++i) {
        const Vec2& a = hull[i];
        const Vec2& b = hull[(i + 1) % hull.size()];
        nearest = std::min(nearest, DistanceToSegment(p, a, b));
        if (naowalk::stability::Orientation(a, b, p) < 0) is_inside = false;
      }
      const double expected = is_inside ? nearest : -nearest;
      (is_inside ? inside : outside)++;
      if (std::abs(SignedDistanceToConvexPolygon(p, hull) - expected) > 1e-15) ++wrong;
    }
  }
  CHECK(wrong == 0);
  CHECK(inside > 1000);
  CHECK(outside > 1000);
}

TEST_CASE("Signed distance to a sole outline (the ground-truth use)", "[stability]") {
  const naowalk::SoleOutline sole;
  const naowalk::Foot foot = naowalk::Foot::kLeft;
  const std::vector<Vec2> outline = {{-sole.back, sole.YMin(foot)},
                                     {sole.front, sole.YMin(foot)},
                                     {sole.front, sole.YMax(foot)},
                                     {-sole.back, sole.YMax(foot)}};
  const double nearest_edge = std::min({sole.front, sole.back, sole.inner, sole.outer});
  CHECK(SignedDistanceToConvexPolygon(Vec2::Zero(), outline) == Approx(nearest_edge));
  CHECK(SignedDistanceToConvexPolygon(Vec2(sole.front + 0.01, 0.0), outline) == Approx(-0.01));
}

TEST_CASE("Signed distance rejects polygons that are not convex counter-clockwise", "[stability]") {
  const Vec2 p(0.0, 0.0);
  CHECK_THROWS_AS(SignedDistanceToConvexPolygon(p, std::vector<Vec2>{}), naowalk::InputError);
  const std::vector<Vec2> clockwise = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  CHECK_THROWS_AS(SignedDistanceToConvexPolygon(p, clockwise), naowalk::InputError);
  const std::vector<Vec2> collinear_vertex = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}};
  CHECK_THROWS_AS(SignedDistanceToConvexPolygon(p, collinear_vertex), naowalk::InputError);
  const std::vector<Vec2> zero_segment = {{0.1, 0}, {0.1, 0}};
  CHECK_THROWS_AS(SignedDistanceToConvexPolygon(p, zero_segment), naowalk::InputError);
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK_THROWS_AS(
      SignedDistanceToConvexPolygon(Vec2(std::numeric_limits<double>::quiet_NaN(), 0), square),
      naowalk::InputError);
}
