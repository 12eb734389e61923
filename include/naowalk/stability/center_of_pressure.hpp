#pragma once
// Centre of pressure from point forces (paper §4.2, eq. 82, after Goswami).

#include <span>

#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// A centre of pressure and the force it was computed from.
struct CopEstimate {
  Vec3 p_cop;            // eq. 82, in the frame of the sensor positions, m; NaN if total is 0
  double total_force_N;  // sum of the forces, N
};

// Eq. 82: x_CoP = sum_i x_i F_i / sum_i F_i, for forces F_i (N, normal to the ground) acting at the
// positions x_i (all in one frame, m). A zero total (no sensor loaded) gives p_cop = NaN: there is
// no centre of pressure. Throws InputError when the spans differ in size, a position is not finite
// or a force is not finite and >= 0. No heap allocation.
CopEstimate CenterOfPressure(std::span<const Vec3> p_sensors, std::span<const double> forces_N);

}  // namespace naowalk::stability
