#include "naowalk/control/controller_options.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::control {

ik::IkOptions WalkIkOptions() {
  ik::IkOptions options;
  options.respect_joint_limits = true;
  options.weights.swing_orientation = 0.05;
  return options;
}

void Validate(const ControllerOptions& options) {
  RequireFinite("speed_fraction", options.speed_fraction);
  RequireInput(options.speed_fraction > 0.0 && options.speed_fraction <= 1.0, "speed_fraction",
               "in (0, 1]", options.speed_fraction);
  RequireFinite("cycle_s", options.cycle_s);
  RequireInput(options.cycle_s > 0.0, "cycle_s", "> 0", options.cycle_s);
  RequireFinite("z_eps", options.stability.z_eps);
  RequireInput(options.stability.z_eps > 0.0 && options.stability.z_eps <= 0.1, "z_eps",
               "in (0, 0.1] m", options.stability.z_eps);
}

}  // namespace naowalk::control
