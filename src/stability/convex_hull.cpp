#include "naowalk/stability/convex_hull.hpp"

#include <algorithm>

#include "naowalk/common/error.hpp"
#include "naowalk/stability/orientation.hpp"

namespace naowalk::stability {

namespace {

// Lowest y first, then lowest x: an exact total order on the points.
bool LowerThenLeft(const Vec2& a, const Vec2& b) {
  return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
}

}  // namespace

int GrahamScanInPlace(std::span<Vec2> points) {
  for (const Vec2& point : points) {
    if (!point.allFinite()) {
      RequireFinite("hull point x", point.x());
      RequireFinite("hull point y", point.y());
    }
  }
  if (points.empty()) return 0;

  // The pivot: lowest, then leftmost. Every other point lies at an angle in [0, pi) from it.
  std::iter_swap(points.begin(), std::min_element(points.begin(), points.end(), LowerThenLeft));
  const Vec2 pivot = points.front();
  // Copies of the pivot have no angle: move them behind the points the scan looks at.
  const auto scan_end = std::partition(points.begin() + 1, points.end(),
                                       [&pivot](const Vec2& point) { return point != pivot; });

  // Sort by angle about the pivot; points on one ray from the pivot nearest first. On a ray with
  // angle in [0, pi), "nearer" is "lower, then left", so the tie-break is exact too, and the whole
  // comparison is a strict weak order.
  std::sort(points.begin() + 1, scan_end, [&pivot](const Vec2& a, const Vec2& b) {
    const int turn = Orientation(pivot, a, b);
    if (turn != 0) return turn > 0;
    return LowerThenLeft(a, b);
  });

  // The scan keeps a stack in points[0, top): a point that does not make a strict left turn with
  // the two below it is popped, which removes duplicates and collinear points. top never exceeds
  // the read index, so the stack can overwrite points already read.
  const int count = static_cast<int>(scan_end - points.begin());
  int top = 1;
  for (int i = 1; i < count; ++i) {
    while (top >= 2 && Orientation(points[top - 2], points[top - 1], points[i]) <= 0) --top;
    points[top++] = points[i];
  }
  return top;
}

int GrahamScan(std::span<const Vec2> points, std::span<Vec2> hull) {
  RequireInput(hull.size() >= points.size(), "hull size", ">= the number of points",
               static_cast<double>(hull.size()));
  std::copy(points.begin(), points.end(), hull.begin());
  return GrahamScanInPlace(hull.first(points.size()));
}

}  // namespace naowalk::stability
