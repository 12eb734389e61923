#include "naowalk/control/walk_statistics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using naowalk::LegAngles;
using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::control::CycleRecord;
using naowalk::control::CycleTruth;
using naowalk::control::WalkStatistics;
using naowalk::stability::MarginStatus;

namespace {

// A measured cycle with this margin (status kOk), IK effort and controller time.
CycleRecord Measured(double margin_m, bool ik_ok = true, int iterations = 3,
                     double cycle_us = 0.0) {
  CycleRecord record;
  record.stability.status = MarginStatus::kOk;
  record.stability.margin_m = margin_m;
  record.stability.cop_S = Vec2::Zero();
  record.ik_ok = ik_ok;
  record.ik.iterations = iterations;
  record.timing.cycle_us = cycle_us;
  return record;
}

// The truth of a cycle: a valid true margin and the contact CoP at cop_S.
CycleTruth Truth(double margin_gt_m, const Vec2& cop_S = Vec2::Zero()) {
  CycleTruth truth;
  truth.margin_valid = true;
  truth.margin_m = margin_gt_m;
  truth.cop_valid = true;
  truth.cop_S = cop_S;
  return truth;
}

}  // namespace

TEST_CASE("Walk statistics: margins, fractions and IK effort", "[control]") {
  WalkStatistics stats(4);
  stats.Add(Measured(0.03, true, 3, 10.0), Truth(0.04));
  stats.Add(Measured(-0.01, false, 5, 30.0), Truth(0.02));
  // Not measured, no true margin: only counted as a cycle.
  CycleRecord unmeasured = Measured(99.0, true, 1, 20.0);
  unmeasured.stability.status = MarginStatus::kNotMeasured;
  CycleTruth no_truth = Truth(99.0);
  no_truth.margin_valid = false;
  stats.Add(unmeasured, no_truth);
  stats.Add(Measured(0.01, true, 3, 40.0), Truth(0.06));
  CHECK(stats.cycles == 4);
  CHECK(stats.measured_cycles == 3);
  CHECK(stats.margin_min_m == Approx(-0.01));
  CHECK(stats.MarginMean() == Approx(0.01));
  CHECK(stats.margin_gt_min_m == Approx(0.02));
  CHECK(stats.MarginGroundTruthMean() == Approx(0.04));
  CHECK(stats.PositiveMarginFraction() == Approx(2.0 / 3.0));
  CHECK(stats.ik_failures == 1);
  CHECK(stats.IkIterationsMean() == Approx(3.0));
  CHECK(stats.CycleUsQuantile(0.5) == Approx(20.0));
  CHECK(stats.CycleUsQuantile(0.99) == Approx(40.0));
  CHECK(stats.CycleUsQuantile(0.0) == Approx(10.0));
}

TEST_CASE("Walk statistics: a margin of degenerate support is not averaged", "[control]") {
  WalkStatistics stats(2);
  CycleRecord degenerate = Measured(-0.02);
  degenerate.stability.status = MarginStatus::kDegenerateSupport;
  stats.Add(degenerate, Truth(0.01));
  stats.Add(Measured(0.02), Truth(0.01));
  CHECK(stats.measured_cycles == 1);
  CHECK(stats.MarginMean() == Approx(0.02));
}

TEST_CASE("Walk statistics: the FSR CoP against the contact CoP, all and double support",
          "[control]") {
  WalkStatistics stats(3);
  CycleRecord single = Measured(0.01);
  single.sample.phase = naowalk::lipm::Phase::kSingleSupport;
  single.stability.cop_S = Vec2(0.003, 0.0);
  stats.Add(single, Truth(0.01, Vec2(0.0, 0.004)));  // 5 mm
  CycleRecord both = Measured(0.01);
  both.sample.phase = naowalk::lipm::Phase::kDoubleSupportEnd;
  both.stability.cop_S = Vec2(0.001, 0.0);
  stats.Add(both, Truth(0.01));  // 1 mm
  CycleTruth no_contact = Truth(0.01, Vec2(1.0, 1.0));
  no_contact.cop_valid = false;
  stats.Add(both, no_contact);  // no true CoP: not compared
  CHECK(stats.cop_error_cycles == 2);
  CHECK(stats.CopErrorMean() == Approx(0.003));
  CHECK(stats.CopErrorDoubleSupportMean() == Approx(0.001));
  CHECK(stats.CopErrorSingleSupportMean() == Approx(0.005));
}

TEST_CASE("Walk statistics: tracking RMS per joint", "[control]") {
  WalkStatistics stats(2);
  CycleRecord record = Measured(0.0);
  record.q_measured[3] = 0.3;
  stats.Add(record, Truth(0.0));
  record.q_measured[3] = -0.4;
  record.q_measured[7] = 0.2;
  stats.Add(record, Truth(0.0));
  const LegAngles rms = stats.TrackingRms();
  CHECK(rms[3] == Approx(std::sqrt((0.09 + 0.16) / 2.0)));
  CHECK(rms[7] == Approx(std::sqrt(0.04 / 2.0)));
  CHECK(rms[0] == 0.0);
}

TEST_CASE("Walk statistics: the plan against the true poses, RMS and largest", "[control]") {
  WalkStatistics stats(2);
  CycleRecord record = Measured(0.0);
  CycleTruth truth = Truth(0.0);
  truth.p_S_torso = -Vec3(0.003, 0.0, 0.004);  // planned at the origin
  truth.p_S_swing = -Vec3(0.0, 0.001, 0.0);
  stats.Add(record, truth);
  truth.p_S_torso = Vec3::Zero();
  truth.p_S_swing = -Vec3(0.0, 0.0, -0.002);
  stats.Add(record, truth);
  CHECK(stats.TorsoTrackingRms() == Approx(std::sqrt(0.005 * 0.005 / 2.0)));
  CHECK(stats.SwingTrackingRms() == Approx(std::sqrt((1e-6 + 4e-6) / 2.0)));
  CHECK(stats.swing_tracking_max_m == Approx(0.002));
}

TEST_CASE("Walk statistics are zero before any cycle", "[control]") {
  const WalkStatistics stats(0);
  CHECK(stats.MarginMean() == 0.0);
  CHECK(stats.CopErrorMean() == 0.0);
  CHECK(stats.CycleUsQuantile(0.5) == 0.0);
  CHECK(stats.TrackingRms().isZero());
  CHECK(stats.TorsoTrackingRms() == 0.0);
  CHECK(stats.SwingTrackingRms() == 0.0);
}
