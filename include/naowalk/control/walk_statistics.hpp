#pragma once
// Running statistics of a walk, cycle by cycle, for its summary (margins, IK effort,
// controller time, tracking error per joint, paper §4.5; the plan against the true poses).

#include <array>
#include <vector>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/control/cycle_truth.hpp"
#include "naowalk/control/walk_controller.hpp"

namespace naowalk::control {

struct WalkStatistics {
  int cycles = 0;
  int measured_cycles = 0;         // cycles with a valid measured margin
  int positive_margin_cycles = 0;  // of those, margin > 0
  double margin_min_m = 0.0;       // measured (FSR) margin, m
  double margin_sum_m = 0.0;
  int truth_cycles = 0;          // cycles with a valid ground-truth margin
  double margin_gt_min_m = 0.0;  // ground truth: contact CoP to the soles' outline, m
  double margin_gt_sum_m = 0.0;
  int ik_failures = 0;
  long ik_iterations_sum = 0;
  std::vector<double> cycle_us;                   // one entry per cycle (reserved up front)
  LegAngles tracking_sq_sum = LegAngles::Zero();  // sum of (reference - measured)^2, rad^2
  double torso_tracking_sq_sum = 0.0;             // sum of |planned - true torso position|^2, m^2
  double swing_tracking_sq_sum = 0.0;             // the same for the moving sole, m^2
  double swing_tracking_max_m = 0.0;
  int cop_error_cycles = 0;                 // cycles with both a measured margin and a true CoP
  double cop_error_sum_m = 0.0;             // sum of |FSR CoP - contact CoP|, m
  int cop_error_double_support_cycles = 0;  // of those, cycles outside single support
  double cop_error_double_support_sum_m = 0.0;

  // Reserves room for `expected_cycles` so Add does not allocate in the 50 Hz loop.
  explicit WalkStatistics(int expected_cycles);

  // One cycle against the truth of its support-sole frame: the measured margin (when measured
  // and MarginStatus::kOk) and the true one (when valid), the FSR CoP against the contact CoP,
  // IK effort, controller time, joint tracking (reference - measured), and the plan (eqs. 76-81)
  // against the true torso and moving sole.
  void Add(const CycleRecord& record, const CycleTruth& truth);

  double MarginMean() const;  // m; 0 without measured cycles
  double MarginGroundTruthMean() const;
  double PositiveMarginFraction() const;  // of measured cycles
  double CopErrorMean() const;            // m; 0 without such cycles
  double CopErrorDoubleSupportMean() const;
  double CopErrorSingleSupportMean() const;
  double IkIterationsMean() const;
  double CycleUsQuantile(double q) const;  // q in [0, 1]; nearest-rank
  LegAngles TrackingRms() const;           // rad per joint
  double TorsoTrackingRms() const;         // m; 0 before any cycle
  double SwingTrackingRms() const;
};

}  // namespace naowalk::control
