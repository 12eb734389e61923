// The stability measurement checked in the simulator: the NAO standing in Bullet (pose B of the
// default walk), the margin measured from the FSRs (paper §4.2-4.3) against the ground truth, the
// contact CoP's distance to the outline of both soles. The sensors sit inside the sole, so the FSR
// margin is expected to be smaller by the distance between the sensor hull and the sole outline.

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <span>

#include "naowalk/control/plan_check.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "naowalk/stability/convex_hull.hpp"
#include "naowalk/stability/sensor_positions.hpp"
#include "naowalk/stability/sole_support.hpp"
#include "naowalk/stability/stability_margin.hpp"

namespace naowalk::stability {
namespace {

constexpr double kSettleS = 0.5;        // contacts settle after PlaceStanding
constexpr double kStandS = 3.0;         // then this long is compared
constexpr double kSampleS = 0.02;       // at the controller's 50 Hz
constexpr double kContactForceN = 0.5;  // a sole touches the ground above this (as `naowalk walk`)

// The edge of a counter-clockwise convex polygon nearest to the inside point p: its outward unit
// normal.
Vec2 NearestEdgeNormal(std::span<const Vec2> polygon_ccw, const Vec2& p) {
  double nearest = 0.0;
  Vec2 normal = Vec2::Zero();
  for (size_t i = 0; i < polygon_ccw.size(); ++i) {
    const Vec2 edge = polygon_ccw[(i + 1) % polygon_ccw.size()] - polygon_ccw[i];
    const Vec2 outward = Vec2(edge.y(), -edge.x()).normalized();
    const double distance = outward.dot(polygon_ccw[i] - p);
    if (i == 0 || distance < nearest) {
      nearest = distance;
      normal = outward;
    }
  }
  return normal;
}

// Support function: how far the points reach along the unit direction n.
double Reach(std::span<const Vec2> points, const Vec2& n) {
  double reach = n.dot(points[0]);
  for (const Vec2& p : points) reach = std::max(reach, n.dot(p));
  return reach;
}

TEST_CASE("Standing in Bullet: FSR margin vs the ground-truth margin of the soles", "[stability]") {
  const lipm::WalkPlan plan(lipm::WalkParams{});
  const control::PlanCheck check = control::CheckPlan(plan, control::ControllerOptions{});
  REQUIRE(check.reachable);
  sim::NaoSim robot(sim::SimOptions{});
  robot.PlaceStanding(check.q_start);
  robot.Advance(kSettleS);

  const Foot support = plan.Support(0);  // S: the first step's support sole, as the walk starts
  const auto s = static_cast<size_t>(support);
  double fsr_sum = 0.0, truth_sum = 0.0, gap_sum = 0.0, cop_error_max = 0.0;
  double fsr_min = 1.0, truth_min = 1.0;
  int samples = 0;
  for (double t = 0.0; t < kStandS - 1e-9; t += kSampleS) {
    INFO("t = " << robot.TimeS() << " s");
    const sim::GroundTruth truth = robot.Truth();
    REQUIRE(truth.feet[0].normal_force > kContactForceN);
    REQUIRE(truth.feet[1].normal_force > kContactForceN);

    // Measured: sensors placed by FK of the encoder angles, CoP and hull from the FSRs.
    const kinematics::FootToFootPoses fk =
        kinematics::FootToFootFk(support, robot.MeasuredLegAngles());
    const std::array<Vec3, kFsrCount> p_S_fk = SensorPositions(support, fk.X_S_swing);
    const StabilityResult measured = Measure(p_S_fk, robot.ReadFsrs(), MeasureOptions{});
    REQUIRE(measured.status == MarginStatus::kOk);

    // Ground truth in the same frame: the contact CoP and the outline of both soles.
    const Iso3 X_S_W = truth.X_W_sole[s].inverse();
    const std::array<Iso3, 2> X_S_sole{X_S_W * truth.X_W_sole[0], X_S_W * truth.X_W_sole[1]};
    const Vec2 p_S_cop = (X_S_W * truth.p_W_cop).head<2>();
    const SoleSupport soles = SupportOfSoles(X_S_sole, {true, true});
    REQUIRE(soles.size >= 3);
    const double margin_true = SupportMargin(soles, p_S_cop);

    const double cop_error = (measured.cop_S - p_S_cop).norm();
    CHECK(cop_error < 0.002);
    CHECK(measured.margin_m > 0.0);
    CHECK(margin_true > 0.0);

    // The expected gap, from the geometry alone: along the outward normal n of the sole edge
    // nearest the CoP, how much less far the sensors (at the true sole poses) reach than the
    // soles. The FSR hull's edge nearest the CoP is parallel to it (the sensors of both feet
    // line up with the soles), so the FSR margin should be smaller by exactly that, up to the
    // CoP error, the sensors' FK-vs-true placement and the two edges' misalignment.
    const std::span<const Vec2> sole_hull(soles.hull_S.data(), static_cast<size_t>(soles.size));
    const Vec2 n = NearestEdgeNormal(sole_hull, p_S_cop);
    std::array<Vec2, kFsrCount> p_S_true;
    double placement_error = 0.0;
    for (Foot foot : {Foot::kLeft, Foot::kRight}) {
      for (int i = FsrOffset(foot); i < FsrOffset(foot) + kFsrPerFoot; ++i) {
        const auto u = static_cast<size_t>(i);
        const Vec3 in_sole(kFsrPositionsInSole[u][0], kFsrPositionsInSole[u][1], 0.0);
        p_S_true[u] = (X_S_sole[static_cast<size_t>(foot)] * in_sole).head<2>();
        placement_error = std::max(placement_error, (p_S_true[u] - p_S_fk[u].head<2>()).norm());
      }
    }
    const double gap = Reach(sole_hull, n) - Reach(p_S_true, n);
    std::array<Vec2, kFsrCount> sensor_hull_storage;
    const int sensor_hull_size = GrahamScan(p_S_true, sensor_hull_storage);
    REQUIRE(sensor_hull_size >= 3);
    const std::span<const Vec2> sensor_hull(sensor_hull_storage.data(),
                                            static_cast<size_t>(sensor_hull_size));
    const Vec2 n_sensors = NearestEdgeNormal(sensor_hull, p_S_cop);
    double farthest = 0.0;
    for (const Vec2& v : sensor_hull) farthest = std::max(farthest, (v - p_S_cop).norm());
    const double misalignment = (n - n_sensors).norm() * farthest;
    const double bound = cop_error + placement_error + misalignment;
    INFO("gap " << gap << " m; bound " << bound << " m (CoP " << cop_error << ", placement "
                << placement_error << ", misalignment " << misalignment << ")");
    CHECK(bound < 0.002);
    CHECK(std::abs((margin_true - measured.margin_m) - gap) <= bound);

    fsr_sum += measured.margin_m;
    truth_sum += margin_true;
    gap_sum += gap;
    fsr_min = std::min(fsr_min, measured.margin_m);
    truth_min = std::min(truth_min, margin_true);
    cop_error_max = std::max(cop_error_max, cop_error);
    ++samples;
    robot.Advance(kSampleS);
  }
  REQUIRE(samples > 0);
  std::printf(
      "standing %.1f s: FSR margin mean %.2f mm (min %.2f), true margin mean %.2f mm (min %.2f), "
      "difference %.2f mm, expected gap %.2f mm, CoP error max %.2g mm\n",
      kStandS, 1e3 * fsr_sum / samples, 1e3 * fsr_min, 1e3 * truth_sum / samples, 1e3 * truth_min,
      1e3 * (truth_sum - fsr_sum) / samples, 1e3 * gap_sum / samples, 1e3 * cop_error_max);
}

}  // namespace
}  // namespace naowalk::stability
