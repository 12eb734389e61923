#include "naowalk/stability/convex_hull.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "exact_grid.hpp"
#include "naowalk/common/error.hpp"
#include "test_support.hpp"

using naowalk::Vec2;
using naowalk::stability::GrahamScan;
using naowalk::stability::GrahamScanInPlace;
using naowalk::testing::FromGrid;
using naowalk::testing::GridOrientation;
using naowalk::testing::GridPoint;
using naowalk::testing::RandomGridIndex;
using naowalk::testing::ToGrid;

namespace {

// Brute-force hull vertices: (a, b) is a hull edge when every point lies strictly left of the
// directed line a -> b or on the closed segment [a, b]; the vertices are the edges' endpoints.
// Exact in integers; a set of one distinct point is its own hull.
std::set<GridPoint> BruteForceHullVertices(const std::vector<GridPoint>& points) {
  const std::set<GridPoint> distinct(points.begin(), points.end());
  if (distinct.size() == 1) return distinct;
  std::set<GridPoint> vertices;
  for (const GridPoint& a : distinct) {
    for (const GridPoint& b : distinct) {
      if (a == b) continue;
      const bool edge = std::all_of(distinct.begin(), distinct.end(), [&](const GridPoint& q) {
        const int turn = GridOrientation(a, b, q);
        if (turn != 0) return turn > 0;
        return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
               std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
      });
      if (edge) {
        vertices.insert(a);
        vertices.insert(b);
      }
    }
  }
  return vertices;
}

// 3 to 16 grid points in [-0.2, 0.2]^2 m: random points, exactly collinear runs, runs nudged off
// their line by one grid unit, and duplicates, in random order; sometimes all on one line or all
// equal.
std::vector<GridPoint> RandomPointSet(std::mt19937_64& rng) {
  const auto integer = [&rng](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  };
  const int n = static_cast<int>(integer(3, 16));
  const std::int64_t shape = integer(0, 9);
  std::vector<GridPoint> points;
  const GridPoint base{RandomGridIndex(rng, 0.1), RandomGridIndex(rng, 0.1)};
  if (shape == 0) {  // all equal
    points.assign(n, base);
  } else if (shape == 1) {  // all on one line
    const GridPoint d{RandomGridIndex(rng, 0.01), RandomGridIndex(rng, 0.01)};
    while (static_cast<int>(points.size()) < n) {
      const std::int64_t t = integer(-8, 8);
      points.push_back({base.x + t * d.x, base.y + t * d.y});
    }
  } else {
    while (static_cast<int>(points.size()) < n) {
      const std::int64_t kind = integer(0, 3);
      if (kind == 0 || points.empty()) {
        points.push_back({RandomGridIndex(rng, 0.2), RandomGridIndex(rng, 0.2)});
      } else if (kind == 1) {
        points.push_back(points[integer(0, static_cast<std::int64_t>(points.size()) - 1)]);
      } else {
        // A run through an existing point, on its line (kind 2) or nudged by a grid unit (kind 3).
        const GridPoint start = points[integer(0, static_cast<std::int64_t>(points.size()) - 1)];
        const GridPoint d{RandomGridIndex(rng, 0.03), RandomGridIndex(rng, 0.03)};
        const std::int64_t length = integer(2, 4);
        for (std::int64_t t = 1; t <= length && static_cast<int>(points.size()) < n; ++t) {
          const std::int64_t nudge_x = kind == 3 ? integer(-1, 1) : 0;
          const std::int64_t nudge_y = kind == 3 ? integer(-1, 1) : 0;
          points.push_back({start.x + t * d.x + nudge_x, start.y + t * d.y + nudge_y});
        }
      }
    }
  }
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

}  // namespace

TEST_CASE("Graham scan finds the brute-force hull of 10000 hard point sets", "[stability]") {
  auto rng = naowalk::testing::SeededRng(53);
  int wrong_vertex_set = 0, not_ccw = 0, wrong_start = 0, input_changed = 0;
  int sizes[4] = {0, 0, 0, 0};  // hulls of 1, 2, 3 and more vertices seen
  for (int trial = 0; trial < 10000; ++trial) {
    const std::vector<GridPoint> grid = RandomPointSet(rng);
    std::vector<Vec2> points;
    for (const GridPoint& p : grid) points.push_back(FromGrid(p));
    const std::vector<Vec2> input = points;
    std::vector<Vec2> hull(points.size());
    const int k = GrahamScan(points, hull);
    if (points != input) ++input_changed;

    std::vector<GridPoint> hull_grid;
    for (int i = 0; i < k; ++i) hull_grid.push_back(ToGrid(hull[i]));
    const std::set<GridPoint> found(hull_grid.begin(), hull_grid.end());
    if (found != BruteForceHullVertices(grid) || static_cast<int>(found.size()) != k) {
      ++wrong_vertex_set;
    }
    if (k >= 3) {
      for (int i = 0; i < k; ++i) {
        if (GridOrientation(hull_grid[i], hull_grid[(i + 1) % k], hull_grid[(i + 2) % k]) <= 0) {
          ++not_ccw;
          break;
        }
      }
    }
    const GridPoint lowest = *std::min_element(grid.begin(), grid.end(), [](auto& a, auto& b) {
      return a.y < b.y || (a.y == b.y && a.x < b.x);
    });
    if (k > 0 && hull_grid.front() != lowest) ++wrong_start;
    ++sizes[std::min(k, 4) - 1];
  }
  CHECK(wrong_vertex_set == 0);
  CHECK(not_ccw == 0);
  CHECK(wrong_start == 0);
  CHECK(input_changed == 0);
  // The generator reaches every kind of hull.
  CHECK(sizes[0] > 100);
  CHECK(sizes[1] > 100);
  CHECK(sizes[2] > 100);
  CHECK(sizes[3] > 1000);
}

TEST_CASE("Graham scan of a square with points on its edges keeps the four corners",
          "[stability]") {
  std::vector<Vec2> points = {{1, 1},   {0, 0},   {0.5, 0},   {1, 0}, {0, 1}, {0.5, 1},
                              {0, 0.5}, {1, 0.5}, {0.5, 0.5}, {1, 1}, {0, 0}};
  const int k = GrahamScanInPlace(points);
  REQUIRE(k == 4);
  CHECK(points[0] == Vec2(0, 0));
  CHECK(points[1] == Vec2(1, 0));
  CHECK(points[2] == Vec2(1, 1));
  CHECK(points[3] == Vec2(0, 1));
}

TEST_CASE("Graham scan of degenerate sets", "[stability]") {
  std::vector<Vec2> none;
  CHECK(GrahamScanInPlace(none) == 0);

  std::vector<Vec2> same = {{0.3, -0.1}, {0.3, -0.1}, {0.3, -0.1}};
  REQUIRE(GrahamScanInPlace(same) == 1);
  CHECK(same[0] == Vec2(0.3, -0.1));

  std::vector<Vec2> line = {{0.2, 0.2}, {0.0, 0.0}, {0.3, 0.3}, {0.1, 0.1}, {0.3, 0.3}};
  REQUIRE(GrahamScanInPlace(line) == 2);
  CHECK(line[0] == Vec2(0.0, 0.0));
  CHECK(line[1] == Vec2(0.3, 0.3));

  std::vector<Vec2> horizontal = {{0.2, 1.0}, {-0.5, 1.0}, {0.7, 1.0}};
  REQUIRE(GrahamScanInPlace(horizontal) == 2);
  CHECK(horizontal[0] == Vec2(-0.5, 1.0));
  CHECK(horizontal[1] == Vec2(0.7, 1.0));
}

TEST_CASE("Graham scan rejects non-finite points and a short output", "[stability]") {
  std::vector<Vec2> points = {{0, 0}, {1, 0}, {0, std::numeric_limits<double>::quiet_NaN()}};
  CHECK_THROWS_AS(GrahamScanInPlace(points), naowalk::InputError);
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Vec2> hull(3);
  CHECK_THROWS_AS(GrahamScan(square, hull), naowalk::InputError);
}
