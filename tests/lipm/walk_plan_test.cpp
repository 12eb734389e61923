#include "naowalk/lipm/walk_plan.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"
#include "naowalk/common/error.hpp"
#include "test_support.hpp"

using naowalk::Foot;
using naowalk::InputError;
using naowalk::Vec3;
using naowalk::lipm::Footstep;
using naowalk::lipm::Phase;
using naowalk::lipm::TimeInterval;
using naowalk::lipm::WalkParams;
using naowalk::lipm::WalkPlan;
using naowalk::lipm::WalkSample;

namespace {

double Diff(double a, double b) { return std::abs(a - b); }
double Diff(const Vec3& a, const Vec3& b) { return (a - b).cwiseAbs().maxCoeff(); }

// The parameter grid of the trajectory tests: the extremes ts = 0.05 s, ts = 300 s, td = 0,
// td = 20 s, and the defaults, times two torso heights and three geometries (one with sx = 0
// and y_off = 0, one with another gravity).
std::vector<WalkParams> Grid(int steps) {
  struct Geometry {
    double sx, sy, y_off, zm, g;
  };
  std::vector<WalkParams> grid;
  for (double ts : {0.05, 0.3, 1.5, 7.5, 300.0}) {
    for (double td : {0.0, 0.02, 0.75, 3.75, 20.0}) {
      for (double zc : {0.25, 0.31}) {
        for (const Geometry& geo :
             {Geometry{0.035, 0.05, 0.016, 0.05, 9.81}, Geometry{0.0, 0.06, 0.0, 0.02, 9.81},
              Geometry{0.1, 0.05, 0.03, 0.2, 3.7}}) {
          WalkParams p;
          p.ts = ts;
          p.td = td;
          p.zc = zc;
          p.sx = geo.sx;
          p.sy = geo.sy;
          p.y_off = geo.y_off;
          p.zm = geo.zm;
          p.g = geo.g;
          p.steps = steps;
          grid.push_back(p);
        }
      }
    }
  }
  return grid;
}

// Eqs. 23-26 evaluated directly in long double (e^{omega ts} fits up to ts = 300 s; these
// equations do not cancel), with the plan's td and with td = 0 (the §2.4 steps).
struct Oracle {
  double omega;
  double alpha_x, beta_x, alpha_y, beta_y;  // normal steps
  double alpha_x0, alpha_y0;                // td = 0
  double mid_speed_x0;                      // td = 0 forward speed mid single support
};

Oracle MakeOracle(const WalkParams& p) {
  using LD = long double;
  const LD omega = std::sqrt(static_cast<LD>(p.g) / p.zc);
  const LD tc = 1 / omega;
  const LD gamma = std::exp(omega * p.ts);
  const LD s_y = static_cast<LD>(p.sy) + p.y_off;  // s'_y of §2.4
  const LD den_x = 2 * tc * (gamma - 1) + p.td * (gamma + 1);
  const LD den_y = 2 * tc * (gamma + 1) + p.td * (gamma - 1);
  Oracle o;
  o.omega = static_cast<double>(omega);
  o.alpha_x = static_cast<double>(2 * p.sx * (gamma + 1) / den_x);    // eq. 24
  o.beta_x = static_cast<double>(p.sx * p.td * (gamma + 1) / den_x);  // eq. 23
  o.alpha_y = static_cast<double>(2 * s_y * (gamma - 1) / den_y);     // eq. 25
  o.beta_y = static_cast<double>(s_y * p.td * (gamma - 1) / den_y);   // eq. 26
  o.alpha_x0 = static_cast<double>(2 * p.sx * (gamma + 1) / (2 * tc * (gamma - 1)));
  o.alpha_y0 = static_cast<double>(2 * s_y * (gamma - 1) / (2 * tc * (gamma + 1)));
  // Eq. 16 with td = 0 differentiated at u = ts / 2: s_x omega / sinh(omega ts / 2).
  o.mid_speed_x0 = static_cast<double>(p.sx * omega / std::sinh(omega * p.ts / 2));
  return o;
}

// A sample in the paper's planning frame of eq. 1: support foot at (s_x, +s_y).
struct Paper {
  Vec3 torso, v_torso, swing, v_swing;
};

Paper ToPaper(const WalkSample& s, const WalkParams& p) {
  const double side = s.support == Foot::kLeft ? 1.0 : -1.0;
  const Vec3 support(p.sx, p.sy, 0.0);
  const Vec3 mirror(1.0, side, 1.0);
  return {s.p_S_torso.cwiseProduct(mirror) + support, s.v_W_torso.cwiseProduct(mirror),
          s.p_S_swing.cwiseProduct(mirror) + support, s.v_W_swing.cwiseProduct(mirror)};
}

bool IsSpecial(const WalkPlan& plan, int step) { return step == 0 || step == plan.StepCount() - 1; }

// World position of one foot in a sample.
Vec3 FootPosition(const WalkSample& s, Foot foot) {
  return s.support == foot ? s.p_W_support : s.p_W_swing;
}
Vec3 FootVelocity(const WalkSample& s, Foot foot) {
  return s.support == foot ? Vec3::Zero() : s.v_W_swing;
}

// Expected torso velocity (x, y) in W at the start and end of a step (see walk_plan.hpp).
Vec3 ExpectedStartVelocity(const WalkPlan& plan, const Oracle& o, int step) {
  const double side = plan.Support(step) == Foot::kLeft ? 1.0 : -1.0;
  if (step == 0) return Vec3(o.mid_speed_x0 / 2, side * o.alpha_y0, 0);
  if (step == plan.StepCount() - 1) return Vec3(o.alpha_x0 / 2, side * o.alpha_y0, 0);
  return Vec3(o.alpha_x, side * o.alpha_y, 0);
}
Vec3 ExpectedEndVelocity(const WalkPlan& plan, const Oracle& o, int step) {
  const double side = plan.Support(step) == Foot::kLeft ? 1.0 : -1.0;
  if (step == 0) return Vec3(o.alpha_x0 / 2, -side * o.alpha_y0, 0);
  if (step == plan.StepCount() - 1) return Vec3(o.mid_speed_x0 / 2, -side * o.alpha_y0, 0);
  return Vec3(o.alpha_x, -side * o.alpha_y, 0);
}

constexpr double kTol = 1e-9;  // the plan's constraint tolerance [m, m/s]

}  // namespace

TEST_CASE("Normal steps meet eqs. 1-11 and 27-31 over the parameter grid", "[lipm]") {
  for (const WalkParams& p : Grid(4)) {
    const WalkPlan plan(p);
    const Oracle o = MakeOracle(p);
    const double ts = p.ts, td = p.td, sx = p.sx, sy = p.sy;
    for (int step = 1; step <= 2; ++step) {
      INFO("ts " << ts << " td " << td << " zc " << p.zc << " sx " << sx << " step " << step);
      auto at = [&](Phase phase, double tau) {
        return ToPaper(plan.SampleStep(step, phase, tau), p);
      };
      for (int i = 0; i <= 4; ++i) {  // both double-support parts
        const double w = td / 2 * i / 4;
        const Paper a = at(Phase::kDoubleSupportStart, w);
        const Paper b = at(Phase::kDoubleSupportEnd, td / 2 + ts + w);
        REQUIRE(Diff(a.torso.x(), o.alpha_x * w) <= kTol);                      // eqs. 2, 6
        REQUIRE(Diff(a.v_torso.x(), o.alpha_x) <= kTol);                        // eq. 6
        REQUIRE(Diff(a.torso.y(), o.alpha_y * w) <= kTol);                      // eqs. 7, 9
        REQUIRE(Diff(a.v_torso.y(), o.alpha_y) <= kTol);                        // eq. 9
        REQUIRE(Diff(b.torso.x(), 2 * sx - o.beta_x + o.alpha_x * w) <= kTol);  // eqs. 4-6
        REQUIRE(Diff(b.v_torso.x(), o.alpha_x) <= kTol);                        // eq. 6
        REQUIRE(Diff(b.torso.y(), o.beta_y - o.alpha_y * w) <= kTol);           // eqs. 7, 8, 10
        REQUIRE(Diff(b.v_torso.y(), -o.alpha_y) <= kTol);                       // eq. 10
        REQUIRE(Diff(a.swing, Vec3(-sx, -sy, 0)) <= kTol);                      // eqs. 27, 29, 37
        REQUIRE(Diff(b.swing, Vec3(3 * sx, -sy, 0)) <= kTol);                   // eqs. 28, 30, 37
        REQUIRE(Diff(a.v_swing, Vec3::Zero()) <= kTol);
        REQUIRE(Diff(b.v_swing, Vec3::Zero()) <= kTol);
      }
      // Ends of the step and of single support (eqs. 2-5, 7-8).
      CHECK(Diff(at(Phase::kDoubleSupportStart, 0).torso.x(), 0) <= kTol);
      CHECK(Diff(at(Phase::kSingleSupport, td / 2).torso.x(), o.beta_x) <= kTol);
      CHECK(Diff(at(Phase::kSingleSupport, td / 2 + ts).torso.x(), 2 * sx - o.beta_x) <= kTol);
      CHECK(Diff(at(Phase::kDoubleSupportEnd, ts + td).torso.x(), 2 * sx) <= kTol);
      CHECK(Diff(at(Phase::kDoubleSupportStart, 0).torso.y(), 0) <= kTol);
      CHECK(Diff(at(Phase::kSingleSupport, td / 2).torso.y(), o.beta_y) <= kTol);
      CHECK(Diff(at(Phase::kSingleSupport, td / 2 + ts).torso.y(), o.beta_y) <= kTol);
      CHECK(Diff(at(Phase::kDoubleSupportEnd, ts + td).torso.y(), 0) <= kTol);
      // Single support: torso height (eq. 11), foot sideways (eq. 37), peak height (eq. 31).
      double highest = -1;
      for (int i = 0; i <= 200; ++i) {
        const Paper s = at(Phase::kSingleSupport, td / 2 + ts * i / 200);
        REQUIRE(Diff(s.torso.z(), p.zc) <= kTol);
        REQUIRE(Diff(s.swing.y(), -sy) <= kTol);
        REQUIRE(s.swing.z() >= 0);
        REQUIRE(s.swing.z() <= p.zm + 1e-15);
        highest = std::max(highest, s.swing.z());
      }
      CHECK(Diff(highest, p.zm) <= kTol);
    }
  }
}

TEST_CASE("The first and last steps meet eqs. 39-48 over the parameter grid", "[lipm]") {
  for (int steps : {2, 4}) {
    for (const WalkParams& p : Grid(steps)) {
      const WalkPlan plan(p);
      const double ts = p.ts, sx = p.sx, sy = p.sy;
      const int last = steps - 1;
      INFO("ts " << ts << " td " << p.td << " zc " << p.zc << " sx " << sx << " steps " << steps);
      auto at = [&](int step, double tau) {
        return ToPaper(plan.SampleStep(step, Phase::kSingleSupport, tau), p);
      };
      CHECK(Diff(at(0, 0).torso.x(), sx) <= kTol);           // eq. 39
      CHECK(Diff(at(0, ts).torso.x(), 2 * sx) <= kTol);      // eq. 40
      CHECK(Diff(at(0, 0).swing.x(), sx) <= kTol);           // eq. 41
      CHECK(Diff(at(0, ts).swing.x(), 3 * sx) <= kTol);      // eq. 42
      CHECK(Diff(at(0, ts / 2).swing.x(), 2 * sx) <= kTol);  // eq. 47 at ts / 2
      CHECK(Diff(at(last, 0).torso.x(), 0) <= kTol);         // eq. 43
      CHECK(Diff(at(last, ts).torso.x(), sx) <= kTol);       // eq. 44
      CHECK(Diff(at(last, 0).swing.x(), -sx) <= kTol);       // eq. 45
      CHECK(Diff(at(last, ts).swing.x(), sx) <= kTol);       // eq. 46
      CHECK(Diff(at(last, ts / 2).swing.x(), 0) <= kTol);    // eq. 48 at ts / 2
      for (int step : {0, last}) {
        CHECK(Diff(at(step, 0).torso.y(), 0) <= kTol);  // y_t of eq. 7 with td = 0
        CHECK(Diff(at(step, ts).torso.y(), 0) <= kTol);
        CHECK(Diff(at(step, 0).swing.z(), 0) <= kTol);
        CHECK(Diff(at(step, ts).swing.z(), 0) <= kTol);
        CHECK(Diff(at(step, ts / 2).swing.z(), p.zm) <= kTol);  // eq. 31
        for (int i = 0; i <= 20; ++i) {
          const Paper s = at(step, ts * i / 20);
          REQUIRE(Diff(s.swing.y(), -sy) <= kTol);   // eq. 37
          REQUIRE(Diff(s.torso.z(), p.zc) <= kTol);  // eq. 11
        }
      }
      // §2.4: x_i(t) = x_t((t + ts) / 2), x_l(t) = x_t(t / 2) and y_t, all with td = 0, where
      // x_t, y_t are the normal step's motion (taken from a td = 0 plan's normal step).
      WalkParams p0 = p;
      p0.td = 0;
      p0.steps = 3;
      const WalkPlan normal0(p0);
      for (int i = 0; i <= 20; ++i) {
        const double tau = ts * i / 20;
        const Paper first = at(0, tau);
        const Paper lastp = at(last, tau);
        const Paper xi = ToPaper(normal0.SampleStep(1, Phase::kSingleSupport, (tau + ts) / 2), p0);
        const Paper xl = ToPaper(normal0.SampleStep(1, Phase::kSingleSupport, tau / 2), p0);
        const Paper yt = ToPaper(normal0.SampleStep(1, Phase::kSingleSupport, tau), p0);
        REQUIRE(Diff(first.torso.x(), xi.torso.x()) <= kTol);
        REQUIRE(Diff(first.v_torso.x(), xi.v_torso.x() / 2) <= kTol);
        REQUIRE(Diff(lastp.torso.x(), xl.torso.x()) <= kTol);
        REQUIRE(Diff(lastp.v_torso.x(), xl.v_torso.x() / 2) <= kTol);
        REQUIRE(Diff(first.torso.y(), yt.torso.y()) <= kTol);
        REQUIRE(Diff(first.v_torso.y(), yt.v_torso.y()) <= kTol);
        REQUIRE(Diff(lastp.torso.y(), yt.torso.y()) <= kTol);
      }
    }
  }
}

TEST_CASE("Positions are continuous everywhere; velocities too, except the stated jumps",
          "[lipm]") {
  for (int steps : {2, 3, 5}) {
    for (const WalkParams& p : Grid(steps)) {
      const WalkPlan plan(p);
      const Oracle o = MakeOracle(p);
      const double ts = p.ts, td = p.td;
      const double tol = 1e-12 * (1 + o.alpha_x + o.alpha_y);  // rounding only
      INFO("ts " << ts << " td " << td << " zc " << p.zc << " sx " << p.sx << " steps " << steps);
      // Phase boundaries inside normal steps: the two phases' formulas agree.
      for (int step = 1; step < steps - 1; ++step) {
        const struct {
          Phase before, after;
          double tau;
        } joints[] = {{Phase::kDoubleSupportStart, Phase::kSingleSupport, td / 2},
                      {Phase::kSingleSupport, Phase::kDoubleSupportEnd, td / 2 + ts}};
        for (const auto& joint : joints) {
          const WalkSample a = plan.SampleStep(step, joint.before, joint.tau);
          const WalkSample b = plan.SampleStep(step, joint.after, joint.tau);
          INFO("step " << step << " tau " << joint.tau);
          REQUIRE(Diff(a.p_W_torso, b.p_W_torso) <= tol);
          REQUIRE(Diff(a.v_W_torso, b.v_W_torso) <= tol);
          REQUIRE(Diff(a.p_W_swing, b.p_W_swing) <= tol);
          REQUIRE(Diff(a.v_W_swing, b.v_W_swing) <= tol);
        }
      }
      // Step boundaries: positions of torso and both feet continuous, feet at rest; torso
      // velocity continuous between normal steps, else the jump stated in walk_plan.hpp.
      for (int step = 0; step + 1 < steps; ++step) {
        const Phase last_phase =
            IsSpecial(plan, step) ? Phase::kSingleSupport : Phase::kDoubleSupportEnd;
        const Phase first_phase =
            IsSpecial(plan, step + 1) ? Phase::kSingleSupport : Phase::kDoubleSupportStart;
        const WalkSample a = plan.SampleStep(step, last_phase, plan.StepDuration(step));
        const WalkSample b = plan.SampleStep(step + 1, first_phase, 0);
        INFO("boundary after step " << step);
        REQUIRE(Diff(a.t, b.t) <= 1e-12 * (1 + b.t));
        REQUIRE(Diff(a.p_W_torso, b.p_W_torso) <= tol);
        for (Foot foot : {Foot::kLeft, Foot::kRight}) {
          REQUIRE(Diff(FootPosition(a, foot), FootPosition(b, foot)) <= tol);
          REQUIRE(Diff(FootVelocity(a, foot), Vec3::Zero()) <= tol);
          REQUIRE(Diff(FootVelocity(b, foot), Vec3::Zero()) <= tol);
        }
        if (!IsSpecial(plan, step) && !IsSpecial(plan, step + 1)) {
          REQUIRE(Diff(a.v_W_torso, b.v_W_torso) <= tol);
        } else {
          REQUIRE(Diff(a.v_W_torso, ExpectedEndVelocity(plan, o, step)) <= kTol);
          REQUIRE(Diff(b.v_W_torso, ExpectedStartVelocity(plan, o, step + 1)) <= kTol);
        }
      }
      // Start from rest and stop: the walk's first and last torso velocities (not zero).
      REQUIRE(Diff(plan.Sample(0).v_W_torso, ExpectedStartVelocity(plan, o, 0)) <= kTol);
      REQUIRE(Diff(plan.Sample(plan.Duration()).v_W_torso,
                   ExpectedEndVelocity(plan, o, steps - 1)) <= kTol);
    }
  }
}

TEST_CASE("The stated velocity jumps are real: first and last steps at the defaults", "[lipm]") {
  // At the defaults the first -> second step jump is ~0.26 m/s sideways (alpha_y with and
  // without td) and the robot starts from rest at ~0.38 m/s sideways.
  const WalkPlan plan{WalkParams{}};
  const Oracle o = MakeOracle(WalkParams{});
  const WalkSample end0 = plan.SampleStep(0, Phase::kSingleSupport, plan.StepDuration(0));
  const WalkSample start1 = plan.SampleStep(1, Phase::kDoubleSupportStart, 0);
  const Vec3 jump = start1.v_W_torso - end0.v_W_torso;
  CHECK(Diff(jump.x(), o.alpha_x - o.alpha_x0 / 2) <= kTol);
  CHECK(Diff(jump.y(), o.alpha_y0 - o.alpha_y) <= kTol);  // the left foot supports step 0
  CHECK(std::abs(jump.y()) > 0.1);
  CHECK(plan.Sample(0).v_W_torso.y() > 0.3);
}

TEST_CASE("Single support obeys eqs. 14-15: RK4 from the phase's state (1e-7 relative)", "[lipm]") {
  // World frame: x'' = w^2 (x - b_x), y'' = omega^2 (y - b_y) with the base b at the support
  // sole, moved y_off outwards (s'_y of §2.4). w = omega in normal steps; w = omega / 2 in the
  // first and last steps, whose x is x_t at half speed (§2.4). The ODE is unstable (e^{omega t}),
  // so RK4 starts from the plan's state at the phase start and runs windows of at most
  // 12 / omega (one window = the whole phase for ts <= 12 / omega, about 2 s at zc = 0.3 m).
  for (double ts : {0.05, 0.3, 1.5, 7.5, 300.0}) {
    for (double td : {0.0, 0.75, 20.0}) {
      for (double zc : {0.25, 0.31}) {
        WalkParams p;
        p.ts = ts;
        p.td = td;
        p.zc = zc;
        p.steps = 3;
        const WalkPlan plan(p);
        const double omega = std::sqrt(p.g / zc);
        for (int step = 0; step < 3; ++step) {
          const TimeInterval ss = plan.PhaseInterval(step, Phase::kSingleSupport);
          const WalkSample begin = plan.SampleStep(step, Phase::kSingleSupport, ss.begin);
          const double side = begin.support == Foot::kLeft ? 1.0 : -1.0;
          const Vec3 base = begin.p_W_support + Vec3(0, side * p.y_off, 0);
          const double wx2 = (IsSpecial(plan, step) ? 0.25 : 1.0) * omega * omega;
          const double wy2 = omega * omega;
          // Amplitudes of x - b_x and y - b_y: largest at the phase's ends.
          const WalkSample end = plan.SampleStep(step, Phase::kSingleSupport, ss.end);
          const double amp_x = std::max(std::abs(begin.p_W_torso.x() - base.x()),
                                        std::abs(end.p_W_torso.x() - base.x()));
          const double amp_y = std::max(std::abs(begin.p_W_torso.y() - base.y()),
                                        std::abs(end.p_W_torso.y() - base.y()));
          const double window = std::min(ts, 12.0 / omega);
          const int substeps = static_cast<int>(std::ceil(window * omega / 0.005));
          double worst = 0;
          for (double t0 = ss.begin; t0 < ss.end - 1e-12; t0 += window) {
            const double t1 = std::min(t0 + window, ss.end);
            const WalkSample s0 = plan.SampleStep(step, Phase::kSingleSupport, t0);
            // State (x - b_x, y - b_y, vx, vy).
            Eigen::Vector4d q(s0.p_W_torso.x() - base.x(), s0.p_W_torso.y() - base.y(),
                              s0.v_W_torso.x(), s0.v_W_torso.y());
            auto f = [&](const Eigen::Vector4d& z) {
              return Eigen::Vector4d(z(2), z(3), wx2 * z(0), wy2 * z(1));
            };
            const double dt = (t1 - t0) / substeps;
            for (int i = 1; i <= substeps; ++i) {
              const Eigen::Vector4d k1 = f(q);
              const Eigen::Vector4d k2 = f(q + dt / 2 * k1);
              const Eigen::Vector4d k3 = f(q + dt / 2 * k2);
              const Eigen::Vector4d k4 = f(q + dt * k3);
              q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
              if (i % 50 != 0 && i != substeps) continue;
              const WalkSample s = plan.SampleStep(step, Phase::kSingleSupport, t0 + i * dt);
              const double ex = Diff(q(0), s.p_W_torso.x() - base.x()) / amp_x;
              const double ey = Diff(q(1), s.p_W_torso.y() - base.y()) / amp_y;
              const double evx = Diff(q(2), s.v_W_torso.x()) / (std::sqrt(wx2) * amp_x);
              const double evy = Diff(q(3), s.v_W_torso.y()) / (omega * amp_y);
              worst = std::max({worst, ex, ey, evx, evy});
            }
          }
          INFO("ts " << ts << " td " << td << " zc " << zc << " step " << step);
          REQUIRE(worst <= 1e-7);
        }
      }
    }
  }
}

TEST_CASE("World frame, support frame (eqs. 76-79) and footsteps chain into one walk", "[lipm]") {
  for (const WalkParams& p : Grid(5)) {
    const WalkPlan plan(p);
    const int n = p.steps;
    INFO("ts " << p.ts << " td " << p.td << " sx " << p.sx);
    // Pose B at both ends: torso midway above the feet side by side.
    const WalkSample first = plan.Sample(0);
    CHECK(Diff(first.p_W_torso, Vec3(0, 0, p.zc)) <= kTol);
    CHECK(Diff(FootPosition(first, Foot::kLeft), Vec3(0, p.sy, 0)) <= kTol);
    CHECK(Diff(FootPosition(first, Foot::kRight), Vec3(0, -p.sy, 0)) <= kTol);
    const double x_end = 2 * (n - 1) * p.sx;
    const WalkSample last = plan.Sample(plan.Duration());
    CHECK(Diff(last.p_W_torso, Vec3(x_end, 0, p.zc)) <= kTol);
    CHECK(Diff(FootPosition(last, Foot::kLeft), Vec3(x_end, p.sy, 0)) <= kTol);
    CHECK(Diff(FootPosition(last, Foot::kRight), Vec3(x_end, -p.sy, 0)) <= kTol);
    CHECK(Diff(plan.Duration(), 2 * p.ts + (n - 2) * (p.ts + p.td)) <= 1e-12);
    // Samples every 20 ms from 0 to Duration(): the last one at most 20 ms before the end.
    const int samples = plan.SampleCount(0.02);
    CHECK((samples - 1) * 0.02 <= plan.Duration() + 1e-9);
    CHECK(samples * 0.02 > plan.Duration() + 1e-9);

    const std::vector<Footstep> footsteps = plan.Footsteps();
    REQUIRE(footsteps.size() == static_cast<std::size_t>(n + 2));
    CHECK(footsteps[0].foot == Foot::kLeft);
    CHECK(footsteps[1].foot == Foot::kRight);
    for (int step = 0; step < n; ++step) {
      INFO("step " << step);
      CHECK(plan.Support(step) == (step % 2 == 0 ? Foot::kLeft : Foot::kRight));
      const TimeInterval ss = plan.PhaseInterval(step, Phase::kSingleSupport);
      const WalkSample touch = plan.SampleStep(step, Phase::kSingleSupport, ss.end);
      const Footstep& landing = footsteps[static_cast<std::size_t>(step) + 2];
      CHECK(landing.foot == naowalk::Other(plan.Support(step)));
      CHECK(Diff(landing.t_land, plan.StepStart(step) + ss.end) <= 1e-12 * (1 + landing.t_land));
      CHECK(Diff(landing.p_W, touch.p_W_swing) <= kTol);
      CHECK(landing.t_land >= footsteps[static_cast<std::size_t>(step) + 1].t_land);
      // The support sole is the previous placement of the support foot, for the whole step.
      // Step 0: the left sole of the start pose; step j > 0: the foot that landed in step j - 1.
      const Footstep& placed = footsteps[static_cast<std::size_t>(step == 0 ? 0 : step + 1)];
      CHECK(placed.foot == plan.Support(step));
      const double duration = plan.StepDuration(step);
      for (int i = 0; i <= 10; ++i) {
        const double t = plan.StepStart(step) + duration * (0.001 + 0.998 * i / 10);
        const WalkSample s = plan.Sample(t);
        REQUIRE(s.step == step);
        REQUIRE(Diff(s.p_W_support, placed.p_W) <= kTol);
        // Eqs. 76-79: p_S = p_W + delta with delta_x = -s_x, delta_y = -side s_y, expressed
        // through the step's planning-frame origin (2 step - 1) s_x (eq. 39 for step 0).
        const double side = s.support == Foot::kLeft ? 1.0 : -1.0;
        const Vec3 origin((2 * step - 1) * p.sx, 0, 0);
        const Vec3 delta(-p.sx, -side * p.sy, 0);
        REQUIRE(Diff(s.p_S_torso, s.p_W_torso - origin + delta) <= kTol);
        REQUIRE(Diff(s.p_S_swing, s.p_W_swing - origin + delta) <= kTol);
        REQUIRE(Diff(s.p_S_torso.z(), p.zc) <= kTol);
      }
    }
  }
}

TEST_CASE("Sample picks the step and phase containing t and clamps t", "[lipm]") {
  const WalkPlan plan{WalkParams{}};
  auto rng = naowalk::testing::SeededRng();
  for (int i = 0; i < 2000; ++i) {
    const double t = naowalk::testing::Uniform(rng, 0, plan.Duration());
    const WalkSample s = plan.Sample(t);
    const double tau = t - plan.StepStart(s.step);
    const TimeInterval in = plan.PhaseInterval(s.step, s.phase);
    INFO("t " << t);
    REQUIRE(s.t == t);
    REQUIRE(tau >= in.begin - 1e-12);
    REQUIRE(tau <= in.end + 1e-12);
    const WalkSample ref = plan.SampleStep(s.step, s.phase, tau);
    REQUIRE(Diff(s.p_W_torso, ref.p_W_torso) <= 1e-15);
    REQUIRE(Diff(s.p_W_swing, ref.p_W_swing) <= 1e-15);
  }
  for (int step = 0; step < plan.StepCount(); ++step) {
    const WalkSample s = plan.Sample(plan.StepStart(step));
    CHECK(s.step == step);
    CHECK(s.phase == (step == 0 || step == plan.StepCount() - 1 ? Phase::kSingleSupport
                                                                : Phase::kDoubleSupportStart));
  }
  CHECK(plan.Sample(-1).t == 0);
  CHECK(Diff(plan.Sample(-1).p_W_torso, plan.Sample(0).p_W_torso) == 0);
  CHECK(plan.Sample(plan.Duration() + 5).t == plan.Duration());
  CHECK(plan.Sample(plan.Duration()).step == plan.StepCount() - 1);
  REQUIRE_THROWS_MATCHES(plan.Sample(std::numeric_limits<double>::quiet_NaN()), InputError,
                         Catch::Message("t must be a number, got nan"));
  REQUIRE_THROWS_MATCHES(plan.SampleStep(0, Phase::kDoubleSupportStart, 0), InputError,
                         Catch::Message("phase double_start does not exist in step 0 (the first "
                                        "and last steps are single support)"));
  REQUIRE_THROWS_MATCHES(plan.StepStart(8), InputError,
                         Catch::Message("step must be in [0, 7], got 8"));
}

TEST_CASE("Sample allocates nothing", "[lipm]") {
  const WalkPlan plan{WalkParams{}};
  double sum = 0;
  const long before = naowalk::testing::AllocationCount();
  for (int i = 0; i <= 10000; ++i) sum += plan.Sample(plan.Duration() * i / 10000).p_W_torso.x();
  const long after = naowalk::testing::AllocationCount();
  CHECK(after == before);
  CHECK(std::isfinite(sum));
  const auto probe = std::make_unique<double>(sum);  // the counter does count in this binary
  CHECK(naowalk::testing::AllocationCount() == after + 1);
}

TEST_CASE("The default walk has 826 controller cycles of 20 ms", "[lipm]") {
  const WalkPlan plan{WalkParams{}};  // 16.5 s: samples at 0, 0.02, ..., 16.5 s
  CHECK(plan.SampleCount(0.02) == 826);
  CHECK(plan.SampleCount(16.5) == 2);
  CHECK_THROWS_AS(plan.SampleCount(0.0), naowalk::InputError);
}
