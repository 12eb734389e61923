#include "naowalk/control/cycle_record.hpp"

#include <limits>

namespace naowalk::control {

const stability::StabilityResult& UnmeasuredStability() {
  static const stability::StabilityResult result = [] {
    stability::StabilityResult r{};
    r.status = stability::MarginStatus::kNotMeasured;
    r.cop_S.setConstant(std::numeric_limits<double>::quiet_NaN());
    r.total_force_N = 0.0;
    r.margin_m = std::numeric_limits<double>::quiet_NaN();
    r.on_ground.fill(false);
    r.hull_size = 0;
    r.hull_S.fill(Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
    return r;
  }();
  return result;
}

}  // namespace naowalk::control
