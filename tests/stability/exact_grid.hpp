#pragma once
// Test-side exact geometry: points on a binary fixed-point grid (coordinates k * 2^-kGridBits with
// integer k), where orientations are computed exactly in 128-bit integers, independently of the
// floating-point predicate under test.

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "naowalk/common/types.hpp"

namespace naowalk::testing {

__extension__ typedef __int128 Int128;

// Grid spacing 2^-52: every grid coordinate of |x| < 1 is an exact double (at most 52 bits), and
// differences times differences fit 128 bits.
inline constexpr int kGridBits = 52;

// A point as integer grid indices.
struct GridPoint {
  std::int64_t x;
  std::int64_t y;
  bool operator==(const GridPoint&) const = default;
  auto operator<=>(const GridPoint&) const = default;
};

// Grid index of a coordinate; throws (a test failure) if the coordinate is not on the grid.
inline std::int64_t GridIndex(double x) {
  const double scaled = std::ldexp(x, kGridBits);
  if (std::trunc(scaled) != scaled || std::abs(scaled) >= std::ldexp(1.0, 60)) {
    throw std::logic_error("coordinate is not on the test grid");
  }
  return static_cast<std::int64_t>(scaled);
}

inline GridPoint ToGrid(const Vec2& p) { return {GridIndex(p.x()), GridIndex(p.y())}; }

// The coordinate of a grid index.
inline double GridValue(std::int64_t k) { return std::ldexp(static_cast<double>(k), -kGridBits); }

inline Vec2 FromGrid(const GridPoint& p) { return {GridValue(p.x), GridValue(p.y)}; }

// Exact sign of (b - a) x (c - a).
inline int GridOrientation(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const Int128 det = Int128(b.x - a.x) * Int128(c.y - a.y) - Int128(b.y - a.y) * Int128(c.x - a.x);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

// A uniformly random grid index for a coordinate in [-range, range].
inline std::int64_t RandomGridIndex(std::mt19937_64& rng, double range) {
  const auto bound = static_cast<std::int64_t>(std::ldexp(range, kGridBits));
  return std::uniform_int_distribution<std::int64_t>(-bound, bound)(rng);
}

}  // namespace naowalk::testing
