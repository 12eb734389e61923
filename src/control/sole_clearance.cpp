#include "naowalk/control/sole_clearance.hpp"

#include <algorithm>
#include <sstream>

#include "naowalk/common/error.hpp"

namespace naowalk::control {

namespace {

// A sole outline on the ground plane: [x_min, x_max] x [y_min, y_max], m.
struct Footprint {
  double x_min, x_max, y_min, y_max;
};

Footprint FootprintAt(const Vec3& p_W_sole, Foot foot, const SoleOutline& sole) {
  return {p_W_sole.x() - sole.back, p_W_sole.x() + sole.front, p_W_sole.y() + sole.YMin(foot),
          p_W_sole.y() + sole.YMax(foot)};
}

// How far two footprints overlap (the smaller of the two axes' overlaps); <= 0 when apart.
double OverlapDepth(const Footprint& a, const Footprint& b) {
  const double x = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double y = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  return std::min(x, y);
}

// Outlines that only touch are apart.
constexpr double kTouchTolerance = 1e-9;  // m

}  // namespace

SoleClearance CheckSoleClearance(const lipm::WalkPlan& plan, double cycle_s,
                                 const SoleOutline& sole) {
  SoleClearance clearance;
  const int samples = plan.SampleCount(cycle_s);
  for (int k = 0; k < samples; ++k) {
    const lipm::WalkSample sample = plan.Sample(k * cycle_s);
    const double depth = OverlapDepth(FootprintAt(sample.p_W_support, sample.support, sole),
                                      FootprintAt(sample.p_W_swing, Other(sample.support), sole));
    if (depth > kTouchTolerance) {
      clearance.clear = false;
      clearance.first_overlap_t = sample.t;
      clearance.depth_m = depth;
      return clearance;
    }
  }
  return clearance;
}

void RequireSolesApart(const SoleClearance& clearance, const lipm::WalkParams& params,
                       const SoleOutline& sole) {
  if (clearance.clear) return;
  std::ostringstream message;
  message << "the soles overlap by " << 1e3 * clearance.depth_m
          << " mm at t = " << clearance.first_overlap_t << " s: sy = " << params.sy
          << " m puts the ankles " << 2e3 * params.sy << " mm apart and each sole reaches "
          << 1e3 * sole.inner << " mm inward; sy must be at least " << sole.inner << " m";
  throw InputError(message.str());
}

}  // namespace naowalk::control
