#include "naowalk/lipm/torso_motion.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::lipm {

namespace {

// Exponentials of one instant of single support, for 0 <= b = omega |u - ts/2| <= h: the
// ratios below are products of these and of constants of h, each factor >= 0 or <= 0 as
// marked, so they neither overflow nor cancel (Appendix A). Three calls per axis and sample.
struct Exponentials {
  double e_q;   // e^{-(h-b)}, in (0, 1]
  double m_q;   // e^{-(h-b)} - 1, in (-1, 0]
  double m_2b;  // e^{-2b} - 1, in (-1, 0]

  Exponentials(double b, double h)
      : e_q(std::exp(-(h - b))), m_q(std::expm1(-(h - b))), m_2b(std::expm1(-2.0 * b)) {}

  // e^{-(h+b)} - 1 = (1 + m_q)(1 + m_2b) - 1, all terms of one sign up to a second-order one.
  double MinusHPlusB() const { return m_q + m_2b + m_q * m_2b; }
};

// sinh(b) / sinh(h) = e^{b-h} (1 - e^{-2b}) / (1 - e^{-2h}); m_2h = e^{-2h} - 1.
double SinhOverSinh(const Exponentials& e, double m_2h) { return e.e_q * (e.m_2b / m_2h); }

// cosh(b) / sinh(h) = e^{b-h} (1 + e^{-2b}) / (1 - e^{-2h}).
double CoshOverSinh(const Exponentials& e, double m_2h) { return e.e_q * (2.0 + e.m_2b) / -m_2h; }

// 1 - sinh(b) / sinh(h) = 2 cosh((h+b)/2) sinh((h-b)/2) / sinh(h)
//                       = (1 + e^{-(h+b)}) (1 - e^{-(h-b)}) / (1 - e^{-2h}).
double OneMinusSinhOverSinh(const Exponentials& e, double m_2h) {
  return (1.0 + e.e_q * (1.0 + e.m_2b)) * (e.m_q / m_2h);
}

// sinh(b) / cosh(h) = e^{b-h} (1 - e^{-2b}) / (1 + e^{-2h}); e_2h = e^{-2h}.
double SinhOverCosh(const Exponentials& e, double e_2h) { return e.e_q * -e.m_2b / (1.0 + e_2h); }

// 1 - cosh(b) / cosh(h) = 2 sinh((h+b)/2) sinh((h-b)/2) / cosh(h)
//                       = (1 - e^{-(h+b)}) (1 - e^{-(h-b)}) / (1 + e^{-2h}).
double OneMinusCoshOverCosh(const Exponentials& e, double e_2h) {
  return e.MinusHPlusB() * e.m_q / (1.0 + e_2h);
}

void RequireTiming(double omega, double ts, double td) {
  NAOWALK_INVARIANT(omega > 0.0 && std::isfinite(omega), "LIPM omega must be positive");
  NAOWALK_INVARIANT(ts > 0.0 && std::isfinite(ts), "single-support time must be positive");
  NAOWALK_INVARIANT(td >= 0.0 && std::isfinite(td), "double-support time must be >= 0");
}

}  // namespace

TorsoForward::TorsoForward(double omega, double ts, double td, double s)
    : omega_(omega), ts_(ts), td_(td), s_(s), h_(omega * ts / 2.0), m_2h_(std::expm1(-omega * ts)) {
  RequireTiming(omega, ts, td);
  const double tanh_h = std::tanh(h_);
  const double k = omega * td / 2.0;
  alpha_ = s * omega / (tanh_h + k);       // eq. 24 with (gamma + 1) / (gamma - 1) = coth h
  beta_ = s * k / (tanh_h + k);            // eq. 23, = alpha_x td / 2
  amplitude_ = s * tanh_h / (tanh_h + k);  // s - beta_x without the subtraction
}

AxisState TorsoForward::At(Phase phase, double t) const {
  switch (phase) {
    case Phase::kDoubleSupportStart: {  // eqs. 2, 3, 6
      const double tc = std::clamp(t, 0.0, td_ / 2.0);
      return {alpha_ * tc, alpha_};
    }
    case Phase::kSingleSupport: {  // eq. 16, odd about the phase's midpoint
      const double u = std::clamp(t, 0.0, ts_);
      const double a = omega_ * (u - ts_ / 2.0);
      const double b = std::min(std::abs(a), h_);
      const Exponentials e(b, h_);
      const double v = amplitude_ * omega_ * CoshOverSinh(e, m_2h_);
      if (a < 0.0) return {beta_ + amplitude_ * OneMinusSinhOverSinh(e, m_2h_), v};
      return {s_ + amplitude_ * SinhOverSinh(e, m_2h_), v};
    }
    case Phase::kDoubleSupportEnd: {  // eqs. 4, 5, 6
      const double tc = std::clamp(t, 0.0, td_ / 2.0);
      return {2.0 * s_ - beta_ + alpha_ * tc, alpha_};
    }
  }
  NAOWALK_INVARIANT(false, "unknown phase");
  return {};
}

TorsoSideways::TorsoSideways(double omega, double ts, double td, double s)
    : omega_(omega), ts_(ts), td_(td), s_(s), h_(omega * ts / 2.0), e_2h_(std::exp(-omega * ts)) {
  RequireTiming(omega, ts, td);
  const double tanh_h = std::tanh(h_);
  const double k = omega * td / 2.0;
  alpha_ = s * omega * tanh_h / (1.0 + k * tanh_h);  // eq. 25, (gamma - 1) / (gamma + 1) = tanh h
  beta_ = s * k * tanh_h / (1.0 + k * tanh_h);       // eq. 26, = alpha_y td / 2
  amplitude_ = s / (1.0 + k * tanh_h);               // s - beta_y without the subtraction
}

AxisState TorsoSideways::At(Phase phase, double t) const {
  switch (phase) {
    case Phase::kDoubleSupportStart: {  // eqs. 7, 8, 9
      const double tc = std::clamp(t, 0.0, td_ / 2.0);
      return {alpha_ * tc, alpha_};
    }
    case Phase::kSingleSupport: {  // eq. 16, even about the phase's midpoint
      const double u = std::clamp(t, 0.0, ts_);
      const double a = omega_ * (u - ts_ / 2.0);
      const double b = std::min(std::abs(a), h_);
      const Exponentials e(b, h_);
      const double speed = amplitude_ * omega_ * SinhOverCosh(e, e_2h_);
      return {beta_ + amplitude_ * OneMinusCoshOverCosh(e, e_2h_), a < 0.0 ? speed : -speed};
    }
    case Phase::kDoubleSupportEnd: {  // eqs. 7, 8, 10
      const double tc = std::clamp(t, 0.0, td_ / 2.0);
      return {beta_ - alpha_ * tc, -alpha_};
    }
  }
  NAOWALK_INVARIANT(false, "unknown phase");
  return {};
}

}  // namespace naowalk::lipm
