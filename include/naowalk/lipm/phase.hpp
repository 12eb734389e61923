#pragma once
// The three phases of a step (paper §2.2).

namespace naowalk::lipm {

// Phase of a step. A normal step is [0, td/2) double support, [td/2, td/2 + ts) single support,
// [td/2 + ts, ts + td] double support; the first and last steps are single support only (§2.4).
enum class Phase { kDoubleSupportStart, kSingleSupport, kDoubleSupportEnd };

// "double_start", "single" or "double_end" (the CSV spelling).
constexpr const char* Name(Phase phase) {
  return phase == Phase::kDoubleSupportStart ? "double_start"
         : phase == Phase::kSingleSupport    ? "single"
                                             : "double_end";
}

}  // namespace naowalk::lipm
