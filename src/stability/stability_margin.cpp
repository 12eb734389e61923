#include "naowalk/stability/stability_margin.hpp"

#include <cmath>
#include <limits>
#include <span>

#include "naowalk/common/error.hpp"
#include "naowalk/stability/center_of_pressure.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/polygon_distance.hpp"

namespace naowalk::stability {

StabilityResult Measure(const std::array<Vec3, kFsrCount>& p_S_sensors, const FsrForces& forces,
                        const MeasureOptions& options) {
  RequireInput(std::isfinite(options.z_eps) && options.z_eps > 0.0, "z_eps", "finite and > 0 m",
               options.z_eps);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  StabilityResult result;
  result.hull_S.fill(Vec2::Constant(kNaN));

  // Algorithm 5: the sensors on the ground span the area of support.
  std::array<double, kFsrCount> weights_N;
  int on_ground_count = 0;
  for (int i = 0; i < kFsrCount; ++i) {
    if (!(std::isfinite(forces[i]) && forces[i] >= 0.0)) {
      RequireInput(false, kFsrNames[i], "finite and >= 0 N", forces[i]);
    }
    if (!std::isfinite(p_S_sensors[i].z())) RequireFinite("sensor position z", p_S_sensors[i].z());
    result.on_ground[i] = p_S_sensors[i].z() < options.z_eps;
    if (result.on_ground[i]) result.hull_S[on_ground_count++] = p_S_sensors[i].head<2>();
    weights_N[i] = (result.on_ground[i] || !options.filter_off_ground) ? forces[i] : 0.0;
  }
  result.hull_size = GrahamScanInPlace(std::span(result.hull_S.data(), on_ground_count));
  for (int i = result.hull_size; i < on_ground_count; ++i) result.hull_S[i] = Vec2::Constant(kNaN);

  // Algorithm 4, eq. 82.
  const CopEstimate cop = CenterOfPressure(p_S_sensors, weights_N);
  result.cop_S = cop.p_cop.head<2>();
  result.total_force_N = cop.total_force_N;

  if (cop.total_force_N == 0.0) {
    result.status = MarginStatus::kNoForce;
    result.margin_m = kNaN;
  } else if (result.hull_size == 0) {
    result.status = MarginStatus::kDegenerateSupport;
    result.margin_m = kNaN;
  } else {
    result.status = result.hull_size >= 3 ? MarginStatus::kOk : MarginStatus::kDegenerateSupport;
    result.margin_m = SignedDistanceToConvexPolygon(
        result.cop_S, std::span<const Vec2>(result.hull_S.data(), result.hull_size));
  }
  return result;
}

}  // namespace naowalk::stability
