#include "naowalk/stability/polygon_distance.hpp"

#include <algorithm>
#include <limits>

#include "naowalk/common/error.hpp"
#include "naowalk/stability/orientation.hpp"

namespace naowalk::stability {

namespace {

// z of the 2D cross product u x v.
double Cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

}  // namespace

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (length_squared == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double SignedDistanceToConvexPolygon(const Vec2& p, std::span<const Vec2> polygon_ccw) {
  const int n = static_cast<int>(polygon_ccw.size());
  RequireInput(n >= 1, "polygon vertex count", ">= 1", n);
  if (!p.allFinite()) {
    RequireFinite("point x", p.x());
    RequireFinite("point y", p.y());
  }
  for (const Vec2& vertex : polygon_ccw) {
    if (!vertex.allFinite()) {
      RequireFinite("polygon vertex x", vertex.x());
      RequireFinite("polygon vertex y", vertex.y());
    }
  }
  if (n == 1) return -(p - polygon_ccw[0]).norm();
  if (n == 2) {
    RequireInput(polygon_ccw[0] != polygon_ccw[1], "segment length", "> 0", 0.0);
    return -DistanceToSegment(p, polygon_ccw[0], polygon_ccw[1]);
  }
  for (int i = 0; i < n; ++i) {
    const int turn =
        Orientation(polygon_ccw[i], polygon_ccw[(i + 1) % n], polygon_ccw[(i + 2) % n]);
    if (turn <= 0) {
      RequireInput(false, "polygon turn (strictly left for convex ccw)", "> 0", turn);
    }
  }

  // Inside, the nearest boundary point of a convex polygon lies on the nearest edge line; the
  // signed distance to each edge line is positive on its left (inner) side.
  double inner = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Vec2& a = polygon_ccw[i];
    const Vec2 edge = polygon_ccw[(i + 1) % n] - a;
    inner = std::min(inner, Cross(edge, p - a) / edge.norm());
  }
  if (inner >= 0.0) return inner;

  // Outside: minus the distance to the nearest edge segment.
  double outer = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    outer = std::min(outer, DistanceToSegment(p, polygon_ccw[i], polygon_ccw[(i + 1) % n]));
  }
  return -outer;
}

}  // namespace naowalk::stability
