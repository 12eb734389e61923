#include "naowalk/control/walk_statistics.hpp"

#include <catch2/catch.hpp>

using naowalk::LegAngles;
using naowalk::control::WalkStatistics;

TEST_CASE("Walk statistics: margins, fractions and IK effort", "[control]") {
  WalkStatistics stats(4);
  const LegAngles zero = LegAngles::Zero();
  stats.Add(true, 0.03, true, 0.04, true, 3, 10.0, zero, zero);
  stats.Add(true, -0.01, true, 0.02, false, 5, 30.0, zero, zero);
  stats.Add(false, 99.0, false, 99.0, true, 1, 20.0, zero, zero);  // invalid margins are ignored
  stats.Add(true, 0.01, true, 0.06, true, 3, 40.0, zero, zero);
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

TEST_CASE("Walk statistics: tracking RMS per joint", "[control]") {
  WalkStatistics stats(2);
  LegAngles reference = LegAngles::Zero();
  LegAngles measured = LegAngles::Zero();
  measured[3] = 0.3;
  stats.Add(true, 0.0, true, 0.0, true, 0, 0.0, reference, measured);
  measured[3] = -0.4;
  measured[7] = 0.2;
  stats.Add(true, 0.0, true, 0.0, true, 0, 0.0, reference, measured);
  const LegAngles rms = stats.TrackingRms();
  CHECK(rms[3] == Approx(std::sqrt((0.09 + 0.16) / 2.0)));
  CHECK(rms[7] == Approx(std::sqrt(0.04 / 2.0)));
  CHECK(rms[0] == 0.0);
}

TEST_CASE("Walk statistics: the plan against the true poses, RMS and largest", "[control]") {
  WalkStatistics stats(2);
  stats.AddPoseTracking(naowalk::Vec3(0.003, 0.0, 0.004), naowalk::Vec3(0.0, 0.001, 0.0));
  stats.AddPoseTracking(naowalk::Vec3(0.0, 0.0, 0.0), naowalk::Vec3(0.0, 0.0, -0.002));
  CHECK(stats.TorsoTrackingRms() == Approx(std::sqrt(0.005 * 0.005 / 2.0)));
  CHECK(stats.SwingTrackingRms() == Approx(std::sqrt((1e-6 + 4e-6) / 2.0)));
  CHECK(stats.swing_tracking_max_m == Approx(0.002));
}

TEST_CASE("Walk statistics are zero before any cycle", "[control]") {
  const WalkStatistics stats(0);
  CHECK(stats.MarginMean() == 0.0);
  CHECK(stats.CycleUsQuantile(0.5) == 0.0);
  CHECK(stats.TrackingRms().isZero());
  CHECK(stats.TorsoTrackingRms() == 0.0);
  CHECK(stats.SwingTrackingRms() == 0.0);
}
