#pragma once
// Before a walk starts: do the two soles ever overlap on the ground plane? A plan whose feet
// would pass through each other (s_y below the soles' inward reach of 38 mm) cannot be walked by
// a real NAO and must stop with a clear message, not walk with interpenetrating feet.

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/lipm/walk_plan.hpp"

namespace naowalk::control {

struct SoleClearance {
  bool clear = true;
  double first_overlap_t = 0.0;  // s, valid when !clear
  double depth_m = 0.0;          // how far the sole outlines overlap then, m (> 0 when !clear)
};

// Samples the plan every cycle_s (> 0) and intersects the two sole outlines (SoleOutline around
// each planned sole position; the plan's soles keep the world's orientation).
SoleClearance CheckSoleClearance(const lipm::WalkPlan& plan, double cycle_s,
                                 const SoleOutline& sole = SoleOutline{});

// Throws InputError naming the overlap, its time and the smallest s_y that keeps the soles apart
// when !clearance.clear.
void RequireSolesApart(const SoleClearance& clearance, const lipm::WalkParams& params,
                       const SoleOutline& sole = SoleOutline{});

}  // namespace naowalk::control
