#pragma once
// Exact 2D orientation predicate: the sign of a 2x2 determinant, the one geometric decision the
// convex hull (paper §4.2, Algorithm 5) and the polygon tests rest on.

#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// Sign of the cross product (b - a) x (c - a): +1 when a, b, c turn counter-clockwise, -1 when
// they turn clockwise, 0 when they are exactly collinear (or two of them coincide).
// The sign is exact for the given doubles: a floating-point filter decides the clear cases and an
// error-free expansion of the determinant decides the rest. Exactness assumes every coordinate is
// zero or of magnitude between 1e-130 and 1e130 (no underflow or overflow in the products); any
// frame, any unit.
int Orientation(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace naowalk::stability
