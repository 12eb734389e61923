#pragma once
// Swing-foot motion during single support (paper §2.3.2 eqs. 32-38, §2.4 eqs. 47-48).
// Frame: the step's planning frame of eq. 1. Time u [s] runs from 0 at lift-off to ts at
// touch-down; outside single support the foot rests on the ground.

#include "naowalk/lipm/axis_state.hpp"

namespace naowalk::lipm {

// The cubic from `from` to `to` [m] over [0, ts] with zero velocity at both ends:
// from + (to - from) (3 s^2 - 2 s^3), s = u / ts (u clamped to [0, ts]).
// Eq. 36 is (from, to) = (-s_x, 3 s_x) (normal step), eq. 47 (s_x, 3 s_x) (first step),
// eq. 48 (-s_x, s_x) (last step). Sideways the foot stays at -s_y (eq. 37).
AxisState SwingForward(double from, double to, double ts, double u);

// Swing-foot height (eq. 38): 16 zm s^2 (1 - s)^2, s = u / ts (u clamped to [0, ts]); zero
// height and velocity at both ends, maximum zm at u = ts / 2 (eq. 31).
AxisState SwingHeight(double zm, double ts, double u);

}  // namespace naowalk::lipm
