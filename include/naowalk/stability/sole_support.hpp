#pragma once
// The true area of support, for the ground-truth margin the paper could not measure: the convex
// hull of the sole outlines (SoleOutline boxes) of the feet that touch the ground, and the
// signed distance of a point (the contact CoP) to it.

#include <array>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// The hull of the soles in contact, in frame S (z ignored), counter-clockwise.
struct SoleSupport {
  int size = 0;                  // vertices; 0 when no foot is in contact
  std::array<Vec2, 8> hull_S{};  // the first `size` entries
};

// Hull of the outline corners of every foot with in_contact[foot], given the sole poses X_S_sole
// (indexed by Foot) in a common frame S. No heap allocation.
SoleSupport SupportOfSoles(const std::array<Iso3, 2>& X_S_sole,
                           const std::array<bool, 2>& in_contact, const SoleOutline& outline = {});

// Signed distance from p_S to the support's edge (> 0 inside); requires support.size >= 3.
double SupportMargin(const SoleSupport& support, const Vec2& p_S);

}  // namespace naowalk::stability
