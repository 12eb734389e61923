#include "walk_summary.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "naowalk/common/error.hpp"

namespace naowalk::app {

namespace {

// text as a JSON string literal.
std::string JsonString(const std::string& text) {
  std::ostringstream out;
  out << '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
          << std::dec;
    } else {
      out << c;
    }
  }
  out << '"';
  return out.str();
}

}  // namespace

std::string SummaryJson(const WalkSummary& s) {
  std::ostringstream out;
  out << std::setprecision(9) << "{\n";
  const auto number = [&out](const char* key, double value) {
    out << "  \"" << key << "\": " << value << ",\n";
  };
  out << "  \"controller\": " << JsonString(s.controller) << ",\n";
  out << "  \"steps_planned\": " << s.steps_planned << ",\n";
  out << "  \"steps_completed\": " << s.steps_completed << ",\n";
  out << "  \"fell\": " << (s.fell ? "true" : "false") << ",\n";
  number("fall_time_s", s.fall_time_s);
  out << "  \"interrupted\": " << (s.interrupted ? "true" : "false") << ",\n";
  out << "  \"diverged\": " << (s.diverged.empty() ? "false" : "true") << ",\n";
  out << "  \"divergence\": " << JsonString(s.diverged) << ",\n";
  number("duration_s", s.duration_s);
  number("distance_m", s.distance_m);
  number("distance_planned_m", s.distance_planned_m);
  number("walk_time_s", s.walk_time_s);
  number("speed_mps", s.speed_mps);
  number("path_error_m", s.path_error_m);
  number("heading_error_rad", s.heading_error_rad);
  number("path_end_x_m", s.path_end_x_m);
  number("path_end_y_m", s.path_end_y_m);
  number("path_end_yaw_rad", s.path_end_yaw_rad);
  number("margin_min_m", s.margin_min_m);
  number("margin_mean_m", s.margin_mean_m);
  number("margin_positive_fraction", s.margin_positive_fraction);
  number("margin_gt_min_m", s.margin_gt_min_m);
  number("margin_gt_mean_m", s.margin_gt_mean_m);
  number("cop_error_mean_m", s.cop_error_mean_m);
  number("cop_error_single_support_mean_m", s.cop_error_single_support_mean_m);
  number("cop_error_double_support_mean_m", s.cop_error_double_support_mean_m);
  out << "  \"ik_failures\": " << s.ik_failures << ",\n";
  number("ik_iterations_mean", s.ik_iterations_mean);
  number("cycle_us_median", s.cycle_us_median);
  number("cycle_us_p99", s.cycle_us_p99);
  out << "  \"tracking_rms_rad\": {";
  for (int i = 0; i < kLegJointCount; ++i) {
    out << (i ? ", " : "") << "\"" << kLegJointNames[i] << "\": " << s.tracking_rms_rad[i];
  }
  out << "},\n";
  number("torso_tracking_rms_m", s.torso_tracking_rms_m);
  number("swing_tracking_rms_m", s.swing_tracking_rms_m);
  number("swing_tracking_max_m", s.swing_tracking_max_m);
  number("real_time_factor", s.real_time_factor);
  out << "  \"cycles\": " << s.cycles << "\n}\n";
  return out.str();
}

std::string SummaryText(const WalkSummary& s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if (!s.diverged.empty()) {
    out << "DIVERGED: " << s.diverged << ", after " << s.steps_completed << " of "
        << s.steps_planned << " steps\n";
  } else if (s.fell) {
    out << "FELL at t = " << s.fall_time_s << " s after " << s.steps_completed << " of "
        << s.steps_planned << " steps\n";
  } else if (s.interrupted) {
    out << "interrupted at t = " << s.duration_s << " s after " << s.steps_completed << " of "
        << s.steps_planned << " steps\n";
  } else {
    out << "walked " << s.steps_completed << " of " << s.steps_planned << " steps in "
        << s.duration_s << " s\n";
  }
  out << "distance " << 1e3 * s.distance_m << " mm of " << 1e3 * s.distance_planned_m
      << " mm planned\n";
  if (s.controller == "balance") {
    out << std::setprecision(3) << "speed " << s.speed_mps << " m/s over " << s.walk_time_s
        << " s; end " << 1e3 * s.path_error_m << " mm and " << s.heading_error_rad
        << " rad from the commanded path\n"
        << std::setprecision(1);
  }
  out << "margin (FSR) min " << 1e3 * s.margin_min_m << " mm, mean " << 1e3 * s.margin_mean_m
      << " mm, > 0 for " << 100.0 * s.margin_positive_fraction << " % of cycles\n";
  out << "margin (ground truth) min " << 1e3 * s.margin_gt_min_m << " mm, mean "
      << 1e3 * s.margin_gt_mean_m << " mm; FSR CoP error mean " << 1e3 * s.cop_error_mean_m
      << " mm\n";
  out << "plan vs ground truth: torso RMS " << 1e3 * s.torso_tracking_rms_m
      << " mm, moving sole RMS " << 1e3 * s.swing_tracking_rms_m << " mm, max "
      << 1e3 * s.swing_tracking_max_m << " mm\n";
  out << "IK failures " << s.ik_failures << ", iterations mean " << s.ik_iterations_mean
      << "; cycle median " << s.cycle_us_median << " us, p99 " << s.cycle_us_p99 << " us\n";
  out << "real time factor " << s.real_time_factor << "\n";
  return out.str();
}

void WriteSummaryJson(const WalkSummary& summary, const std::string& path) {
  const std::filesystem::path file(path);
  std::error_code ignored;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ignored);
  std::ofstream out(path);
  out << SummaryJson(summary);
  if (!out) throw InputError("cannot write the summary '" + path + "'");
}

}  // namespace naowalk::app
