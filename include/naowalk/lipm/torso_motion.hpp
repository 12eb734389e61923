#pragma once
// Torso motion of one normal step along one horizontal axis (paper §2.3.1, eqs. 2-26), in the
// numerically stable form that Appendix A asks for.
//
// Frame: the step's planning frame of eq. 1 (origin at the ground projection of the torso at the
// start of the step, x forward, y towards the support foot). The LIPM base is at coordinate s of
// the axis (s_x forward; s'_y = s_y + y_off sideways, §2.4).
//
// Stable form. Substituting eqs. 23-26 into eqs. 16-18 (as Appendix A suggests) and writing the
// single-support solution around the midpoint of the phase, with omega = sqrt(g / zc),
// h = omega ts / 2, k = omega td / 2 and a = omega (u - ts / 2) for u in [0, ts]:
//   forward : x(u) - s = (s - beta_x) sinh(a) / sinh(h),  alpha_x = s omega / (tanh h + k)
//   sideways: y(u) - s = -(s - beta_y) cosh(a) / cosh(h), alpha_y = s omega tanh h / (1 + k tanh h)
// (eqs. 24 and 25 with gamma = e^{2h}: (gamma + 1) / (gamma - 1) = coth h). The ratios are then
// evaluated with e^{-x}, x >= 0, and expm1 only, and the position is written as the phase-end
// value plus a non-negative term, e.g. y = beta_y + (s - beta_y) (cosh h - cosh a) / cosh h with
// cosh h - cosh a = 2 sinh((h + a) / 2) sinh((h - a) / 2). So nothing overflows for any ts and
// no nearly equal numbers are subtracted: the A_p cancellation of Appendix A (ts high, td low)
// and the B_p one (ts low, td high) do not occur.

#include "naowalk/lipm/axis_state.hpp"
#include "naowalk/lipm/phase.hpp"

namespace naowalk::lipm {

// Forward (x) torso motion of a normal step: eqs. 2-6 and 14, 16-18, 22-24. The torso goes
// from 0 to 2 s, odd about (ts + td) / 2, with speed alpha_x in both double-support parts.
class TorsoForward {
 public:
  // omega = sqrt(g / zc) [1/s], ts, td [s], s = s_x [m]. Requires omega > 0, ts > 0, td >= 0.
  TorsoForward(double omega, double ts, double td, double s);

  // Double-support speed alpha_x [m/s] (eq. 24).
  double alpha() const { return alpha_; }
  // Position at the end of the first double-support part, beta_x = alpha_x td / 2 [m] (eq. 23).
  double beta() const { return beta_; }

  // State at time t [s] after the start of `phase` (t is clamped to the phase's length):
  // eqs. 2-3, 6 (kDoubleSupportStart), eq. 16 (kSingleSupport), eqs. 4-6 (kDoubleSupportEnd).
  AxisState At(Phase phase, double t) const;

 private:
  double omega_, ts_, td_, s_;
  double h_;          // omega ts / 2
  double m_2h_;       // e^{-2h} - 1
  double alpha_;      // eq. 24
  double beta_;       // eq. 23
  double amplitude_;  // s - beta_x >= 0, the single-support amplitude
};

// Sideways (y) torso motion of a normal step: eqs. 7-10 and 15, 16-18, 25-26. The torso goes
// from 0 towards the base s and back to 0, even about (ts + td) / 2, with speed alpha_y in the
// first double-support part and -alpha_y in the last.
class TorsoSideways {
 public:
  // omega = sqrt(g / zc) [1/s], ts, td [s], s = s'_y = s_y + y_off [m] (§2.4).
  TorsoSideways(double omega, double ts, double td, double s);

  // Double-support speed alpha_y [m/s] (eq. 25).
  double alpha() const { return alpha_; }
  // Position at both ends of single support, beta_y = alpha_y td / 2 [m] (eq. 26).
  double beta() const { return beta_; }

  // State at time t [s] after the start of `phase` (clamped to the phase's length):
  // eqs. 7-9 (kDoubleSupportStart), eq. 16 (kSingleSupport), eqs. 7-8, 10 (kDoubleSupportEnd).
  AxisState At(Phase phase, double t) const;

 private:
  double omega_, ts_, td_, s_;
  double h_;          // omega ts / 2
  double e_2h_;       // e^{-2h}
  double alpha_;      // eq. 25
  double beta_;       // eq. 26
  double amplitude_;  // s - beta_y > 0, the single-support amplitude
};

}  // namespace naowalk::lipm
