#include "naowalk/stability/center_of_pressure.hpp"

#include <cmath>
#include <limits>

#include "naowalk/common/error.hpp"

namespace naowalk::stability {

CopEstimate CenterOfPressure(std::span<const Vec3> p_sensors, std::span<const double> forces_N) {
  RequireInput(p_sensors.size() == forces_N.size(), "number of forces",
               "the number of sensor positions", static_cast<double>(forces_N.size()));
  Vec3 moment = Vec3::Zero();
  double total_N = 0.0;
  for (std::size_t i = 0; i < p_sensors.size(); ++i) {
    const double force_N = forces_N[i];
    // Checks out of line only on failure: this runs every control cycle.
    if (!(std::isfinite(force_N) && force_N >= 0.0)) {
      RequireInput(false, "sensor force", "finite and >= 0 N", force_N);
    }
    if (!p_sensors[i].allFinite()) {
      for (int axis = 0; axis < 3; ++axis) RequireFinite("sensor position", p_sensors[i][axis]);
    }
    moment += force_N * p_sensors[i];
    total_N += force_N;
  }
  if (total_N == 0.0) return {Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), 0.0};
  return {moment / total_N, total_N};  // eq. 82
}

}  // namespace naowalk::stability
