#pragma once
// The end-of-walk summary: printed on stdout and written as <out>/summary.json.

#include <string>
#include <vector>

#include "naowalk/common/nao_layout.hpp"

namespace naowalk::app {

struct WalkSummary {
  std::string controller = "paper";  // "paper" or "balance"
  int steps_planned = 0;
  int steps_completed = 0;  // steps whose end the robot reached standing
  bool fell = false;
  double fall_time_s = 0.0;  // walk time of the fall; 0 when it did not fall
  bool interrupted = false;  // stopped by SIGINT
  std::string diverged;      // "simulation diverged at t = ...: reason", or "" (it did not)
  double duration_s = 0.0;   // walk time simulated
  double distance_m = 0.0;   // torso x walked (ground truth)
  double distance_planned_m = 0.0;
  // The balance walk (zero for the paper's): time from the first lift-off to the last landing,
  // the torso's straight-line distance over it, and the final torso against the commanded path's
  // end (ground truth).
  double walk_time_s = 0.0;
  double speed_mps = 0.0;
  double path_error_m = 0.0;
  double heading_error_rad = 0.0;
  double path_end_x_m = 0.0;  // the commanded path's end (world frame): x, y, heading
  double path_end_y_m = 0.0;
  double path_end_yaw_rad = 0.0;
  double margin_min_m = 0.0;  // measured (FSR) margin
  double margin_mean_m = 0.0;
  double margin_positive_fraction = 0.0;  // of measured cycles
  double margin_gt_min_m = 0.0;           // ground truth: contact CoP to the soles' outline
  double margin_gt_mean_m = 0.0;
  double cop_error_mean_m = 0.0;  // |FSR CoP - contact CoP|
  double cop_error_single_support_mean_m = 0.0;
  double cop_error_double_support_mean_m = 0.0;
  int ik_failures = 0;
  double ik_iterations_mean = 0.0;
  double cycle_us_median = 0.0;
  double cycle_us_p99 = 0.0;
  LegAngles tracking_rms_rad = LegAngles::Zero();  // per joint: reference - measured
  // The planned torso and moving-sole positions against the simulation's, support-sole frame.
  double torso_tracking_rms_m = 0.0;
  double swing_tracking_rms_m = 0.0;
  double swing_tracking_max_m = 0.0;
  double real_time_factor = 0.0;  // simulated s per wall-clock s
  int cycles = 0;
};

// The summary as a JSON object (keys as the fields, tracking_rms_rad by joint name).
std::string SummaryJson(const WalkSummary& summary);

// A few human-readable lines.
std::string SummaryText(const WalkSummary& summary);

// Writes SummaryJson to path (creating its folder); InputError naming the path on failure.
void WriteSummaryJson(const WalkSummary& summary, const std::string& path);

}  // namespace naowalk::app
