#pragma once
// Signed distance from a point to a convex polygon: the stability margin of paper §4.2 (CoP to the
// nearest edge of the area of support), and equally the ground-truth margin (contact CoP to the
// sole outline).

#include <span>

#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// Distance from p to the closed segment [a, b] (a == b allowed: distance to the point). Any frame
// and unit.
double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

// Signed distance from p to the boundary of a convex polygon, in the unit of the coordinates:
// positive inside (the distance to the nearest edge), 0 on the boundary, negative outside (minus
// the distance to the polygon). polygon_ccw lists the vertices counter-clockwise, each consecutive
// triple (cyclically) turning strictly left, as GrahamScan returns them; a simple polygon is
// assumed (a polygon winding twice is not detected). Degenerate polygons have no inside: for 2
// vertices (a segment) and 1 vertex (a point) the result is minus the distance to it, <= 0.
// Throws InputError for no vertices, two equal vertices of a segment, a triple of 3+ vertices not
// turning strictly left, or non-finite coordinates. No heap allocation.
double SignedDistanceToConvexPolygon(const Vec2& p, std::span<const Vec2> polygon_ccw);

}  // namespace naowalk::stability
