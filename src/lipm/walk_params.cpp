#include "naowalk/lipm/walk_params.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::lipm {

namespace {
// Finite and lo <= value <= hi (or lo < value when lo is open).
void RequireRange(const char* name, double value, double lo, bool lo_open, double hi,
                  const char* requirement) {
  RequireFinite(name, value);
  const bool above = lo_open ? value > lo : value >= lo;
  RequireInput(above && value <= hi, name, requirement, value);
}
}  // namespace

void Validate(const WalkParams& params) {
  RequireRange("sx", params.sx, 0.0, false, 0.2, "in [0, 0.2] m");
  RequireRange("sy", params.sy, 0.0, true, 0.5, "in (0, 0.5] m");
  RequireRange("ts", params.ts, 0.05, false, 300.0, "in [0.05, 300] s");
  RequireRange("td", params.td, 0.0, false, 20.0, "in [0, 20] s");
  // zc from 1 cm: a smaller one makes the LIPM's sqrt(g / zc) overflow (found by fuzzing a log's
  // walk_params_t: zc 1e-310 aborted the plan), and no walk lives down there.
  RequireRange("zc", params.zc, 0.01, false, 1.0, "in [0.01, 1] m");
  RequireRange("zm", params.zm, 0.0, false, 0.2, "in [0, 0.2] m");
  RequireRange("y_off", params.y_off, 0.0, false, 0.1, "in [0, 0.1] m");
  RequireRange("g", params.g, 0.1, false, 100.0, "in [0.1, 100] m/s^2");
  RequireInput(params.steps >= 2 && params.steps <= 1000, "steps", "in [2, 1000]", params.steps);
}

}  // namespace naowalk::lipm
