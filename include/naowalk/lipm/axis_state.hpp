#pragma once
// Position and velocity along one axis, the unit the trajectory formulas return.

namespace naowalk::lipm {

// Position [m] and velocity [m/s] along one axis of the frame the producing function names.
struct AxisState {
  double p = 0.0;
  double v = 0.0;
};

}  // namespace naowalk::lipm
