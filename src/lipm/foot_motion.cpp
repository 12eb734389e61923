#include "naowalk/lipm/foot_motion.hpp"

#include <algorithm>

namespace naowalk::lipm {

AxisState SwingForward(double from, double to, double ts, double u) {
  // Eqs. 36, 47, 48 in normalised time s = u / ts: x = from + (to - from)(3 s^2 - 2 s^3).
  const double s = std::clamp(u, 0.0, ts) / ts;
  const double span = to - from;
  return {from + span * s * s * (3.0 - 2.0 * s), span * 6.0 * s * (1.0 - s) / ts};
}

AxisState SwingHeight(double zm, double ts, double u) {
  // Eq. 38 in normalised time: z = 16 zm s^2 (1 - s)^2.
  const double s = std::clamp(u, 0.0, ts) / ts;
  const double r = 1.0 - s;
  return {16.0 * zm * s * s * r * r, 32.0 * zm * s * r * (1.0 - 2.0 * s) / ts};
}

}  // namespace naowalk::lipm
