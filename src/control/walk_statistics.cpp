#include "naowalk/control/walk_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace naowalk::control {

WalkStatistics::WalkStatistics(int expected_cycles) {
  cycle_us.reserve(static_cast<std::size_t>(std::max(expected_cycles, 0)));
}

void WalkStatistics::Add(bool margin_valid, double margin_m, bool truth_valid, double margin_gt_m,
                         bool ik_ok, int ik_iterations, double cycle_us_value,
                         const LegAngles& q_reference, const LegAngles& q_measured) {
  ++cycles;
  if (margin_valid) {
    margin_min_m = measured_cycles == 0 ? margin_m : std::min(margin_min_m, margin_m);
    margin_sum_m += margin_m;
    if (margin_m > 0.0) ++positive_margin_cycles;
    ++measured_cycles;
  }
  if (truth_valid) {
    margin_gt_min_m = truth_cycles == 0 ? margin_gt_m : std::min(margin_gt_min_m, margin_gt_m);
    margin_gt_sum_m += margin_gt_m;
    ++truth_cycles;
  }
  if (!ik_ok) ++ik_failures;
  ik_iterations_sum += ik_iterations;
  cycle_us.push_back(cycle_us_value);
  tracking_sq_sum += (q_reference - q_measured).cwiseAbs2();
}

double WalkStatistics::MarginMean() const {
  return measured_cycles == 0 ? 0.0 : margin_sum_m / measured_cycles;
}

double WalkStatistics::MarginGroundTruthMean() const {
  return truth_cycles == 0 ? 0.0 : margin_gt_sum_m / truth_cycles;
}

double WalkStatistics::PositiveMarginFraction() const {
  return measured_cycles == 0 ? 0.0 : static_cast<double>(positive_margin_cycles) / measured_cycles;
}

double WalkStatistics::IkIterationsMean() const {
  return cycles == 0 ? 0.0 : static_cast<double>(ik_iterations_sum) / cycles;
}

double WalkStatistics::CycleUsQuantile(double q) const {
  if (cycle_us.empty()) return 0.0;
  std::vector<double> sorted = cycle_us;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size()));
  const std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

void WalkStatistics::AddPoseTracking(const Vec3& torso_error, const Vec3& swing_error) {
  ++pose_cycles;
  torso_tracking_sq_sum += torso_error.squaredNorm();
  swing_tracking_sq_sum += swing_error.squaredNorm();
  swing_tracking_max_m = std::max(swing_tracking_max_m, swing_error.norm());
}

double WalkStatistics::TorsoTrackingRms() const {
  return pose_cycles == 0 ? 0.0 : std::sqrt(torso_tracking_sq_sum / pose_cycles);
}

double WalkStatistics::SwingTrackingRms() const {
  return pose_cycles == 0 ? 0.0 : std::sqrt(swing_tracking_sq_sum / pose_cycles);
}

LegAngles WalkStatistics::TrackingRms() const {
  if (cycles == 0) return LegAngles::Zero();
  return (tracking_sq_sum / cycles).cwiseSqrt();
}

}  // namespace naowalk::control
