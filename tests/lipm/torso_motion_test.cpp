#include "naowalk/lipm/torso_motion.hpp"

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <limits>

using naowalk::lipm::AxisState;
using naowalk::lipm::Phase;
using naowalk::lipm::TorsoForward;
using naowalk::lipm::TorsoSideways;

namespace {

// |a - b|, for CHECK(Diff(a, b) <= tolerance).
double Diff(double a, double b) { return std::abs(a - b); }

// The paper's naive evaluation, eqs. 16-18 with alpha, beta from eqs. 23-26, in precision T.
// Only a test oracle: it cancels (Appendix A) and overflows for long ts.
template <typename T>
struct NaiveAxis {
  T omega, s, alpha, beta, a, b;

  // p(u), u = time since the start of single support (eq. 16 / 19).
  T P(T u) const { return a * std::exp(omega * u) + b * std::exp(-omega * u) + s; }
  T V(T u) const { return omega * (a * std::exp(omega * u) - b * std::exp(-omega * u)); }
};

template <typename T>
NaiveAxis<T> Naive(bool forward, T omega, T ts, T td, T s) {
  const T tc = 1 / omega;                // sqrt(zc / g)
  const T gamma = std::exp(omega * ts);  // gamma(td/2 + ts) of eq. 19
  NaiveAxis<T> n{omega, s, 0, 0, 0, 0};
  if (forward) {
    const T den = 2 * tc * (gamma - 1) + td * (gamma + 1);
    n.alpha = 2 * s * (gamma + 1) / den;  // eq. 24
    n.beta = s * td * (gamma + 1) / den;  // eq. 23
  } else {
    const T den = 2 * tc * (gamma + 1) + td * (gamma - 1);
    n.alpha = 2 * s * (gamma - 1) / den;  // eq. 25
    n.beta = s * td * (gamma - 1) / den;  // eq. 26
  }
  n.a = (n.beta - s + n.alpha * tc) / 2;  // eq. 17
  n.b = (n.beta - s - n.alpha * tc) / 2;  // eq. 18
  return n;
}

double Omega(double zc, double g = 9.81) { return std::sqrt(g / zc); }

}  // namespace

TEST_CASE("Single support equals the naive eqs. 16-18 where those are well conditioned", "[lipm]") {
  for (double ts : {0.05, 0.3, 1.5, 3.0}) {
    for (double td : {0.0, 0.02, 0.75, 3.75, 20.0}) {
      for (double zc : {0.25, 0.31}) {
        for (double s : {0.035, 0.066}) {
          const double omega = Omega(zc);
          const double h = omega * ts / 2;
          for (bool forward : {true, false}) {
            const auto naive = Naive<long double>(forward, omega, ts, td, s);
            // The oracle's own error: eq. 17's terms are at most s / tanh(h) and carry
            // relative error ~LDBL_EPSILON, multiplied by up to e^{2h} in eq. 16.
            const double oracle_error = 64 * LDBL_EPSILON * (s / std::tanh(h)) * std::exp(2 * h);
            const double tol_p = 1e-15 + oracle_error;
            const double tol_v = 1e-15 + omega * oracle_error;
            const TorsoForward fwd(omega, ts, td, s);
            const TorsoSideways side(omega, ts, td, s);
            for (int i = 0; i <= 40; ++i) {
              const double u = ts * i / 40;
              const AxisState got =
                  forward ? fwd.At(Phase::kSingleSupport, u) : side.At(Phase::kSingleSupport, u);
              INFO("forward " << forward << " ts " << ts << " td " << td << " zc " << zc << " s "
                              << s << " u " << u);
              REQUIRE(std::abs(got.p - static_cast<double>(naive.P(u))) <= tol_p);
              REQUIRE(std::abs(got.v - static_cast<double>(naive.V(u))) <= tol_v);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("alpha and beta are eqs. 23-26 for every ts, including ts = 300 s", "[lipm]") {
  for (double ts : {0.05, 0.3, 1.5, 7.5, 300.0}) {
    for (double td : {0.0, 0.02, 0.75, 20.0}) {
      const double omega = Omega(0.3);
      const double s = 0.05;
      // long double holds e^{omega ts} up to ts = 300 (e^1716), and eqs. 23-26 do not cancel.
      const auto nx = Naive<long double>(true, omega, ts, td, s);
      const auto ny = Naive<long double>(false, omega, ts, td, s);
      const TorsoForward fwd(omega, ts, td, s);
      const TorsoSideways side(omega, ts, td, s);
      INFO("ts " << ts << " td " << td);
      CHECK(fwd.alpha() == Approx(static_cast<double>(nx.alpha)).epsilon(1e-13));
      CHECK(fwd.beta() == Approx(static_cast<double>(nx.beta)).epsilon(1e-13));
      CHECK(side.alpha() == Approx(static_cast<double>(ny.alpha)).epsilon(1e-13));
      CHECK(side.beta() == Approx(static_cast<double>(ny.beta)).epsilon(1e-13));
    }
  }
}

TEST_CASE("Double support moves at constant speed alpha (eqs. 2-10)", "[lipm]") {
  const double omega = Omega(0.3);
  const double ts = 1.5, td = 0.75, s = 0.035;
  const TorsoForward fwd(omega, ts, td, s);
  const TorsoSideways side(omega, ts, td, s);
  for (int i = 0; i <= 10; ++i) {
    const double t = td / 2 * i / 10;
    CHECK(Diff(fwd.At(Phase::kDoubleSupportStart, t).p, fwd.alpha() * t) <= 1e-15);
    CHECK(fwd.At(Phase::kDoubleSupportStart, t).v == fwd.alpha());
    CHECK(Diff(fwd.At(Phase::kDoubleSupportEnd, t).p, 2 * s - fwd.beta() + fwd.alpha() * t) <=
          1e-15);
    CHECK(fwd.At(Phase::kDoubleSupportEnd, t).v == fwd.alpha());
    CHECK(Diff(side.At(Phase::kDoubleSupportStart, t).p, side.alpha() * t) <= 1e-15);
    CHECK(side.At(Phase::kDoubleSupportStart, t).v == side.alpha());
    CHECK(Diff(side.At(Phase::kDoubleSupportEnd, t).p, side.beta() - side.alpha() * t) <= 1e-15);
    CHECK(side.At(Phase::kDoubleSupportEnd, t).v == -side.alpha());
  }
}

TEST_CASE("Single-support velocity is the derivative of the position", "[lipm]") {
  for (double ts : {0.05, 1.5, 7.5}) {
    for (double td : {0.0, 0.75, 20.0}) {
      const double omega = Omega(0.3);
      const double s = 0.05;
      const TorsoForward fwd(omega, ts, td, s);
      const TorsoSideways side(omega, ts, td, s);
      const double delta = 1e-5 / omega;
      for (int i = 1; i < 20; ++i) {
        const double u = ts * i / 20;
        for (bool forward : {true, false}) {
          auto at = [&](double x) {
            return forward ? fwd.At(Phase::kSingleSupport, x) : side.At(Phase::kSingleSupport, x);
          };
          const double fd = (at(u + delta).p - at(u - delta).p) / (2 * delta);
          INFO("forward " << forward << " ts " << ts << " td " << td << " u " << u);
          REQUIRE(Diff(at(u).v, fd) <= 1e-8 * omega * s);
        }
      }
    }
  }
}

TEST_CASE("Appendix A: for high ts and low td the stable form beats the naive one", "[lipm]") {
  // ts high, td low: eq. 17 subtracts s from alpha sqrt(zc/g) ~ s (Appendix A) and multiplies
  // the rounding noise by e^{omega ts}. The exact end-of-single-support states are known from
  // eqs. 4 and 8: x = 2 s - beta_x, y = beta_y, with speeds alpha_x and -alpha_y.
  const double omega = Omega(0.3);
  const double s = 0.035;
  for (double ts : {4.0, 10.0}) {
    for (double td : {0.0, 0.02}) {
      for (bool forward : {true, false}) {
        const auto exact = Naive<long double>(forward, omega, ts, td, s);  // alpha, beta only
        const double p_end = static_cast<double>(forward ? 2 * s - exact.beta : exact.beta);
        const auto naive = Naive<double>(forward, omega, ts, td, s);
        const double naive_error = std::abs(naive.P(ts) - p_end);
        const AxisState stable =
            forward ? TorsoForward(omega, ts, td, s).At(Phase::kSingleSupport, ts)
                    : TorsoSideways(omega, ts, td, s).At(Phase::kSingleSupport, ts);
        const double stable_error = std::abs(stable.p - p_end);
        INFO("forward " << forward << " ts " << ts << " td " << td << " naive error " << naive_error
                        << " stable error " << stable_error);
        CHECK(stable_error <= 1e-15);
        CHECK(naive_error > 1e-9);
        CHECK(naive_error > 1e4 * stable_error);
      }
    }
  }
}

TEST_CASE("ts = 300 s: the naive form overflows, the stable one meets eqs. 3-4 and 8", "[lipm]") {
  const double omega = Omega(0.3);
  const double ts = 300, td = 0.75, s = 0.05;
  const auto naive = Naive<double>(true, omega, ts, td, s);
  CHECK_FALSE(std::isfinite(naive.P(ts)));
  const TorsoForward fwd(omega, ts, td, s);
  const TorsoSideways side(omega, ts, td, s);
  for (int i = 0; i <= 100; ++i) {
    const double u = ts * i / 100;
    const AxisState x = fwd.At(Phase::kSingleSupport, u);
    const AxisState y = side.At(Phase::kSingleSupport, u);
    REQUIRE(std::isfinite(x.p));
    REQUIRE(std::isfinite(x.v));
    REQUIRE(std::isfinite(y.p));
    REQUIRE(std::isfinite(y.v));
    REQUIRE(x.p >= fwd.beta());
    REQUIRE(x.p <= 2 * s - fwd.beta());
    REQUIRE(y.p >= side.beta());
    REQUIRE(y.p <= s);
  }
  CHECK(Diff(fwd.At(Phase::kSingleSupport, 0).p, fwd.beta()) <= 1e-15);
  CHECK(Diff(fwd.At(Phase::kSingleSupport, ts / 2).p, s) <= 1e-15);
  CHECK(Diff(fwd.At(Phase::kSingleSupport, ts).p, 2 * s - fwd.beta()) <= 1e-15);
  CHECK(fwd.At(Phase::kSingleSupport, ts).v == Approx(fwd.alpha()).epsilon(1e-14));
  CHECK(Diff(side.At(Phase::kSingleSupport, 0).p, side.beta()) <= 1e-15);
  CHECK(Diff(side.At(Phase::kSingleSupport, ts).p, side.beta()) <= 1e-15);
  CHECK(side.At(Phase::kSingleSupport, ts).v == Approx(-side.alpha()).epsilon(1e-14));
}
