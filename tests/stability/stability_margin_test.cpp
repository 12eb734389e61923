#include "naowalk/stability/stability_margin.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/stability/center_of_pressure.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/polygon_distance.hpp"
#include "naowalk/stability/sensor_positions.hpp"
#include "test_support.hpp"

using naowalk::Foot;
using naowalk::FsrForces;
using naowalk::Iso3;
using naowalk::kFsrCount;
using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::stability::MarginStatus;
using naowalk::stability::Measure;
using naowalk::stability::MeasureOptions;
using naowalk::stability::StabilityResult;
using Positions = std::array<Vec3, kFsrCount>;

namespace {

constexpr double kHalf = 0.05;  // half side of the test square, m

// Left (support) sensors on a square of side 2 kHalf about the origin (FL, FR, RL, RR), right
// (swing) sensors lifted 5 cm, 3 kHalf ahead.
Positions SquareSupport() {
  return {Vec3(kHalf, kHalf, 0),
          Vec3(kHalf, -kHalf, 0),
          Vec3(-kHalf, kHalf, 0),
          Vec3(-kHalf, -kHalf, 0),
          Vec3(3 * kHalf, kHalf / 2, 0.05),
          Vec3(3 * kHalf, -kHalf / 2, 0.05),
          Vec3(3 * kHalf, kHalf / 2, 0.05),
          Vec3(3 * kHalf, -kHalf / 2, 0.05)};
}

FsrForces Forces(double support_N, double swing_N) {
  FsrForces f;
  f << support_N, support_N, support_N, support_N, swing_N, swing_N, swing_N, swing_N;
  return f;
}

std::set<std::pair<double, double>> AsSet(const Vec2* points, int count) {
  std::set<std::pair<double, double>> set;
  for (int i = 0; i < count; ++i) set.insert({points[i].x(), points[i].y()});
  return set;
}

// Double support: the right (swing) sole 0.1 m to the right of the left (support) one, raised dz,
// moved dx forward and turned by yaw.
Positions DoubleSupport(double dx, double dz, double yaw = 0.0) {
  Iso3 X_S_swing = Iso3::Identity();
  X_S_swing.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  X_S_swing.pretranslate(Vec3(dx, -0.1, dz));
  return naowalk::stability::SensorPositions(Foot::kLeft, X_S_swing);
}

}  // namespace

TEST_CASE("Square support, CoP at the centre: margin is half the side", "[stability]") {
  const StabilityResult r = Measure(SquareSupport(), Forces(10, 0), MeasureOptions{});
  REQUIRE(r.status == MarginStatus::kOk);
  CHECK(r.hull_size == 4);
  CHECK(r.total_force_N == 40.0);
  CHECK(r.cop_S.norm() < 1e-15);
  CHECK(r.margin_m == Approx(kHalf).epsilon(1e-14));
  for (int i = 0; i < kFsrCount; ++i) CHECK(r.on_ground[i] == (i < 4));
  for (int i = r.hull_size; i < kFsrCount; ++i) CHECK(std::isnan(r.hull_S[i].x()));
}

TEST_CASE("Square support, CoP on an edge: margin 0", "[stability]") {
  FsrForces f = Forces(0, 0);
  f[0] = f[1] = 7.0;  // front-left and front-right: CoP at the middle of the front edge
  const StabilityResult r = Measure(SquareSupport(), f, MeasureOptions{});
  REQUIRE(r.status == MarginStatus::kOk);
  CHECK(r.cop_S.x() == Approx(kHalf));
  CHECK(r.margin_m == Approx(0.0).margin(1e-15));
}

TEST_CASE("Square support, CoP outside: minus the distance to the hull", "[stability]") {
  // Unfiltered, the loaded lifted sensors at x = 3 kHalf pull the CoP to x = 1.5 kHalf.
  const StabilityResult r =
      Measure(SquareSupport(), Forces(10, 10), MeasureOptions{.filter_off_ground = false});
  REQUIRE(r.status == MarginStatus::kOk);
  CHECK(r.hull_size == 4);
  CHECK(r.total_force_N == 80.0);
  CHECK(r.cop_S.x() == Approx(1.5 * kHalf));
  CHECK(r.margin_m == Approx(-0.5 * kHalf));
}

TEST_CASE("Collinear sensors on the ground: a degenerate segment", "[stability]") {
  Positions p = SquareSupport();
  for (int i = 0; i < 4; ++i) p[i] = Vec3(-kHalf + i * (2 * kHalf / 3), 0.0, 0.0);
  const StabilityResult on_segment = Measure(p, Forces(5, 0), MeasureOptions{});
  CHECK(on_segment.status == MarginStatus::kDegenerateSupport);
  REQUIRE(on_segment.hull_size == 2);
  CHECK(AsSet(on_segment.hull_S.data(), 2) ==
        std::set<std::pair<double, double>>{{-kHalf, 0.0}, {kHalf, 0.0}});
  CHECK(on_segment.margin_m == Approx(0.0).margin(1e-15));

  // A lifted sensor counted unfiltered moves the CoP off the segment: margin = -|y| of the CoP.
  p[4] = Vec3(0.0, 0.02, 0.05);
  FsrForces f = Forces(5, 0);
  f[4] = 20.0;
  const StabilityResult off_segment = Measure(p, f, MeasureOptions{.filter_off_ground = false});
  CHECK(off_segment.status == MarginStatus::kDegenerateSupport);
  CHECK(off_segment.cop_S.y() == Approx(0.02 * 20.0 / 40.0));
  CHECK(off_segment.margin_m == Approx(-0.02 * 20.0 / 40.0));

  // All ground sensors at one spot: a point.
  for (int i = 0; i < 4; ++i) p[i] = Vec3(0.01, 0.0, 0.0);
  const StabilityResult point = Measure(p, f, MeasureOptions{.filter_off_ground = false});
  CHECK(point.status == MarginStatus::kDegenerateSupport);
  CHECK(point.hull_size == 1);
  CHECK(point.margin_m == Approx(-(point.cop_S - Vec2(0.01, 0.0)).norm()));
  CHECK(point.margin_m < 0.0);
}

TEST_CASE("Zero force: status kNoForce, NaN CoP and margin", "[stability]") {
  const StabilityResult none = Measure(SquareSupport(), Forces(0, 0), MeasureOptions{});
  CHECK(none.status == MarginStatus::kNoForce);
  CHECK(none.total_force_N == 0.0);
  CHECK(std::isnan(none.cop_S.x()));
  CHECK(std::isnan(none.margin_m));
  CHECK(none.hull_size == 4);

  // Only the lifted foot reads a force: no force when filtered, a CoP outside when not.
  const StabilityResult filtered = Measure(SquareSupport(), Forces(0, 2), MeasureOptions{});
  CHECK(filtered.status == MarginStatus::kNoForce);
  const StabilityResult unfiltered =
      Measure(SquareSupport(), Forces(0, 2), MeasureOptions{.filter_off_ground = false});
  CHECK(unfiltered.status == MarginStatus::kOk);
  CHECK(unfiltered.margin_m == Approx(-2 * kHalf));
}

TEST_CASE("No sensor on the ground, unfiltered: degenerate with NaN margin", "[stability]") {
  Positions p = SquareSupport();
  for (Vec3& position : p) position.z() = 0.02;
  const StabilityResult r = Measure(p, Forces(3, 3), MeasureOptions{.filter_off_ground = false});
  CHECK(r.status == MarginStatus::kDegenerateSupport);
  CHECK(r.hull_size == 0);
  CHECK(std::isnan(r.margin_m));
  CHECK(r.total_force_N == 24.0);
}

TEST_CASE("Sensors at or above z_eps are off the ground", "[stability]") {
  for (const double z_eps : {0.01, 0.001}) {
    for (const double dz : {-0.002, 0.0, 0.5 * z_eps, 0.999 * z_eps, z_eps, 1.001 * z_eps, 0.03}) {
      const Positions p = DoubleSupport(0.03, dz);
      FsrForces f;
      for (int i = 0; i < kFsrCount; ++i) f[i] = 1.0 + i;
      const StabilityResult r = Measure(p, f, MeasureOptions{.z_eps = z_eps});
      INFO("z_eps " << z_eps << ", dz " << dz);
      const bool swing_down = p[4].z() < z_eps;
      std::vector<Vec2> ground;
      std::vector<Vec3> ground_3d;
      std::vector<double> ground_f;
      for (int i = 0; i < kFsrCount; ++i) {
        CHECK(r.on_ground[i] == (i < 4 || swing_down));
        if (r.on_ground[i]) {
          ground.push_back(p[i].head<2>());
          ground_3d.push_back(p[i]);
          ground_f.push_back(f[i]);
        }
      }
      std::vector<Vec2> hull(ground.size());
      const int k = naowalk::stability::GrahamScan(ground, hull);
      REQUIRE(r.hull_size == k);
      CHECK(AsSet(r.hull_S.data(), k) == AsSet(hull.data(), k));
      CHECK(r.hull_size == (swing_down ? 6 : 4));
      const auto cop = naowalk::stability::CenterOfPressure(ground_3d, ground_f);
      CHECK(naowalk::testing::MaxAbsDiff(r.cop_S, cop.p_cop.head<2>()) < 1e-15);
      CHECK(r.total_force_N == Approx(cop.total_force_N));
    }
  }
}

TEST_CASE("Filtering drops the readings of lifted sensors from the CoP only", "[stability]") {
  const Positions p = DoubleSupport(0.04, 0.02, 0.2);
  FsrForces f;
  f << 20, 15, 18, 12, 0.4, 0.3, 0.5, 0.2;  // small in-air readings on the lifted foot
  const StabilityResult on = Measure(p, f, MeasureOptions{});
  const StabilityResult off = Measure(p, f, MeasureOptions{.filter_off_ground = false});
  const std::vector<Vec3> support(p.begin(), p.begin() + 4);
  const std::vector<double> support_f(f.data(), f.data() + 4);
  const auto cop_support = naowalk::stability::CenterOfPressure(support, support_f);
  const auto cop_all =
      naowalk::stability::CenterOfPressure(p, std::span<const double>(f.data(), kFsrCount));
  CHECK(on.total_force_N == Approx(65.0));
  CHECK(off.total_force_N == Approx(66.4));
  CHECK(naowalk::testing::MaxAbsDiff(on.cop_S, cop_support.p_cop.head<2>()) < 1e-15);
  CHECK(naowalk::testing::MaxAbsDiff(off.cop_S, cop_all.p_cop.head<2>()) < 1e-15);
  CHECK((on.cop_S - off.cop_S).norm() > 1e-4);
  CHECK(on.on_ground == off.on_ground);
  CHECK(on.hull_size == off.hull_size);
  CHECK(AsSet(on.hull_S.data(), on.hull_size) == AsSet(off.hull_S.data(), off.hull_size));
  CHECK(on.margin_m != off.margin_m);
}

TEST_CASE("Measure agrees with its pieces on random poses and forces", "[stability]") {
  auto rng = naowalk::testing::SeededRng(57);
  using naowalk::testing::Uniform;
  int ok = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Positions p = DoubleSupport(Uniform(rng, -0.08, 0.08), Uniform(rng, -0.005, 0.02),
                                      Uniform(rng, -0.3, 0.3));
    FsrForces f;
    for (int i = 0; i < kFsrCount; ++i) f[i] = Uniform(rng, 0.0, 25.0);
    const StabilityResult r = Measure(p, f, MeasureOptions{});
    REQUIRE(r.status == MarginStatus::kOk);
    const double expected = naowalk::stability::SignedDistanceToConvexPolygon(
        r.cop_S, std::span<const Vec2>(r.hull_S.data(), r.hull_size));
    REQUIRE(r.margin_m == expected);
    // The filtered CoP of loaded support sensors lies inside the area of support.
    REQUIRE(r.margin_m >= 0.0);
    const StabilityResult again = Measure(p, f, MeasureOptions{});
    REQUIRE(again.margin_m == r.margin_m);
    REQUIRE(again.cop_S == r.cop_S);
    ++ok;
  }
  CHECK(ok == 2000);
}

TEST_CASE("Measure makes no heap allocation", "[stability]") {
  const Positions p = DoubleSupport(0.03, 0.004, 0.1);
  FsrForces f;
  f << 20, 15, 18, 12, 4, 3, 5, 2;
  double sink = 0.0;
  const long before = naowalk::testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) sink += Measure(p, f, MeasureOptions{}).margin_m;
  const long after = naowalk::testing::AllocationCount();
  CHECK(after == before);
  CHECK(std::isfinite(sink));
  const auto probe = std::make_unique<double>(sink);  // the counter does count in this binary
  CHECK(naowalk::testing::AllocationCount() == after + 1);
}

TEST_CASE("Measure rejects bad options, forces and positions", "[stability]") {
  const Positions p = SquareSupport();
  CHECK_THROWS_AS(Measure(p, Forces(1, 0), MeasureOptions{.z_eps = 0.0}), naowalk::InputError);
  CHECK_THROWS_AS(Measure(p, Forces(1, 0), MeasureOptions{.z_eps = std::nan("")}),
                  naowalk::InputError);
  CHECK_THROWS_MATCHES(Measure(p, Forces(1, -0.5), MeasureOptions{}), naowalk::InputError,
                       Catch::Message("RFsrFL must be finite and >= 0 N, got -0.5"));
  CHECK_THROWS_AS(Measure(p, Forces(std::nan(""), 0), MeasureOptions{}), naowalk::InputError);
  Positions bad = p;
  bad[2].x() = std::nan("");
  CHECK_THROWS_AS(Measure(bad, Forces(1, 0), MeasureOptions{}), naowalk::InputError);
}
