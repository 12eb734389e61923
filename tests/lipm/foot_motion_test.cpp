#include "naowalk/lipm/foot_motion.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using naowalk::lipm::AxisState;
using naowalk::lipm::SwingForward;
using naowalk::lipm::SwingHeight;

namespace {

// |a - b|, for CHECK(Diff(a, b) <= tolerance).
double Diff(double a, double b) { return std::abs(a - b); }

// A polynomial a t^3 + b t^2 + c t + d as printed in the paper, and its derivative.
struct Cubic {
  double a, b, c, d;
  double P(double t) const { return ((a * t + b) * t + c) * t + d; }
  double V(double t) const { return (3 * a * t + 2 * b) * t + c; }
};

}  // namespace

TEST_CASE("Swing forward motion is the cubic of eqs. 36, 47 and 48", "[lipm]") {
  for (double sx : {0.0, 0.035, 0.2}) {
    for (double ts : {0.05, 1.5, 300.0}) {
      const double t3 = ts * ts * ts, t2 = ts * ts;
      const Cubic eq36{-8 * sx / t3, 12 * sx / t2, 0, -sx};
      const Cubic eq47{-4 * sx / t3, 6 * sx / t2, 0, sx};
      const Cubic eq48{-4 * sx / t3, 6 * sx / t2, 0, -sx};
      for (int i = 0; i <= 50; ++i) {
        const double u = ts * i / 50;
        INFO("sx " << sx << " ts " << ts << " u " << u);
        const AxisState normal = SwingForward(-sx, 3 * sx, ts, u);
        const AxisState first = SwingForward(sx, 3 * sx, ts, u);
        const AxisState last = SwingForward(-sx, sx, ts, u);
        REQUIRE(Diff(normal.p, eq36.P(u)) <= 1e-14);
        REQUIRE(Diff(normal.v, eq36.V(u)) <= 1e-14 / ts);
        REQUIRE(Diff(first.p, eq47.P(u)) <= 1e-14);
        REQUIRE(Diff(first.v, eq47.V(u)) <= 1e-14 / ts);
        REQUIRE(Diff(last.p, eq48.P(u)) <= 1e-14);
        REQUIRE(Diff(last.v, eq48.V(u)) <= 1e-14 / ts);
      }
    }
  }
}

TEST_CASE("Swing forward motion meets eqs. 32-35: rest at both ends", "[lipm]") {
  const double sx = 0.035, ts = 1.5;
  CHECK(SwingForward(-sx, 3 * sx, ts, 0).p == -sx);                   // eq. 32
  CHECK(SwingForward(-sx, 3 * sx, ts, 0).v == 0);                     // eq. 33
  CHECK(Diff(SwingForward(-sx, 3 * sx, ts, ts).p, 3 * sx) <= 1e-16);  // eq. 34
  CHECK(SwingForward(-sx, 3 * sx, ts, ts).v == 0);                    // eq. 35
  // Outside [0, ts] the foot rests at the nearer end.
  CHECK(SwingForward(-sx, 3 * sx, ts, -1).p == -sx);
  CHECK(Diff(SwingForward(-sx, 3 * sx, ts, ts + 1).p, 3 * sx) <= 1e-16);
  CHECK(SwingForward(-sx, 3 * sx, ts, ts + 1).v == 0);
}

TEST_CASE("Swing height is eq. 38 with its maximum zm at ts / 2 (eq. 31)", "[lipm]") {
  for (double zm : {0.0, 0.05, 0.2}) {
    for (double ts : {0.05, 1.5, 300.0}) {
      const double t2 = ts * ts, t3 = t2 * ts, t4 = t3 * ts;
      double highest = 0;
      for (int i = 0; i <= 1000; ++i) {
        const double u = ts * i / 1000;
        const double eq38 =
            16 * zm / t4 * u * u * u * u - 32 * zm / t3 * u * u * u + 16 * zm / t2 * u * u;
        const double eq38_dot = 64 * zm / t4 * u * u * u - 96 * zm / t3 * u * u + 32 * zm / t2 * u;
        const AxisState z = SwingHeight(zm, ts, u);
        INFO("zm " << zm << " ts " << ts << " u " << u);
        REQUIRE(Diff(z.p, eq38) <= 1e-14);
        REQUIRE(Diff(z.v, eq38_dot) <= 1e-14 / ts);
        REQUIRE(z.p >= 0);
        REQUIRE(z.p <= zm);
        highest = std::max(highest, z.p);
      }
      CHECK(Diff(highest, zm) <= 1e-15);
      CHECK(Diff(SwingHeight(zm, ts, ts / 2).p, zm) <= 1e-15);
      CHECK(Diff(SwingHeight(zm, ts, ts / 2).v, 0) <= 1e-15);
      CHECK(SwingHeight(zm, ts, 0).p == 0);
      CHECK(SwingHeight(zm, ts, 0).v == 0);
      CHECK(SwingHeight(zm, ts, ts).p == 0);
      CHECK(SwingHeight(zm, ts, ts).v == 0);
    }
  }
}
