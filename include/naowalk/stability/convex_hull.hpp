#pragma once
// Convex hull of 2D points by Graham scan: the area of support of paper §4.2, Algorithm 5 (the
// hull of the force sensors on the ground), usable on any point set.

#include <span>

#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// Graham scan in place. Reorders points so that points[0, k) is their convex hull, counter-
// clockwise, starting at the lowest (then leftmost) point, with no repeated and no collinear
// vertices, and returns k; points[k, n) is left unspecified. k is 0 for no points, 1 when all
// points coincide, 2 when all are collinear (the two extremes), otherwise >= 3. Every turn is
// decided by the exact Orientation predicate, so duplicates and collinear runs cannot confuse it.
// Any frame and unit. Throws InputError for a non-finite coordinate. No heap allocation.
int GrahamScanInPlace(std::span<Vec2> points);

// Graham scan writing the hull to hull[0, k) and returning k, as GrahamScanInPlace; points is left
// untouched. hull must hold at least points.size() entries (InputError otherwise); hull[k, n) is
// left unspecified.
int GrahamScan(std::span<const Vec2> points, std::span<Vec2> hull);

}  // namespace naowalk::stability
