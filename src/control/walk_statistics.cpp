#include "naowalk/control/walk_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace naowalk::control {

WalkStatistics::WalkStatistics(int expected_cycles) {
  cycle_us.reserve(static_cast<std::size_t>(std::max(expected_cycles, 0)));
}

void WalkStatistics::Add(const CycleRecord& record, const CycleTruth& truth) {
  ++cycles;
  const bool measured = record.stability.status == stability::MarginStatus::kOk;
  if (measured) {
    const double margin_m = record.stability.margin_m;
    margin_min_m = measured_cycles == 0 ? margin_m : std::min(margin_min_m, margin_m);
    margin_sum_m += margin_m;
    if (margin_m > 0.0) ++positive_margin_cycles;
    ++measured_cycles;
  }
  if (truth.margin_valid) {
    margin_gt_min_m =
        truth_cycles == 0 ? truth.margin_m : std::min(margin_gt_min_m, truth.margin_m);
    margin_gt_sum_m += truth.margin_m;
    ++truth_cycles;
  }
  if (measured && truth.cop_valid) {
    const double error = (record.stability.cop_S - truth.cop_S).norm();
    cop_error_sum_m += error;
    ++cop_error_cycles;
    if (record.sample.phase != lipm::Phase::kSingleSupport) {
      cop_error_double_support_sum_m += error;
      ++cop_error_double_support_cycles;
    }
  }
  if (!record.ik_ok) ++ik_failures;
  ik_iterations_sum += record.ik.iterations;
  cycle_us.push_back(record.timing.cycle_us);
  tracking_sq_sum += (record.q_warm - record.q_measured).cwiseAbs2();
  const Vec3 torso_error = record.desired.X_S_torso.translation() - truth.p_S_torso;
  const Vec3 swing_error = record.desired.X_S_swing.translation() - truth.p_S_swing;
  torso_tracking_sq_sum += torso_error.squaredNorm();
  swing_tracking_sq_sum += swing_error.squaredNorm();
  swing_tracking_max_m = std::max(swing_tracking_max_m, swing_error.norm());
}

double WalkStatistics::CopErrorMean() const {
  return cop_error_cycles == 0 ? 0.0 : cop_error_sum_m / cop_error_cycles;
}

double WalkStatistics::CopErrorSingleSupportMean() const {
  const int single = cop_error_cycles - cop_error_double_support_cycles;
  return single == 0 ? 0.0 : (cop_error_sum_m - cop_error_double_support_sum_m) / single;
}

double WalkStatistics::CopErrorDoubleSupportMean() const {
  return cop_error_double_support_cycles == 0
             ? 0.0
             : cop_error_double_support_sum_m / cop_error_double_support_cycles;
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

double WalkStatistics::TorsoTrackingRms() const {
  return cycles == 0 ? 0.0 : std::sqrt(torso_tracking_sq_sum / cycles);
}

double WalkStatistics::SwingTrackingRms() const {
  return cycles == 0 ? 0.0 : std::sqrt(swing_tracking_sq_sum / cycles);
}

LegAngles WalkStatistics::TrackingRms() const {
  if (cycles == 0) return LegAngles::Zero();
  return (tracking_sq_sum / cycles).cwiseSqrt();
}

}  // namespace naowalk::control
