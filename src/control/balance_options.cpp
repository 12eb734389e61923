#include "naowalk/control/balance_options.hpp"

#include <cstdio>

#include "naowalk/common/error.hpp"

namespace naowalk::control {

void Validate(const BalanceOptions& o) {
  Validate(o.steps);
  Validate(o.script, o.limits);
  const auto within = [](const char* name, double value, double low, double high) {
    RequireFinite(name, value);
    char range[64];
    std::snprintf(range, sizeof range, "in [%g, %g]", low, high);
    RequireInput(value >= low && value <= high, name, range, value);
  };
  within("step period", o.steps.step_period_s, 0.15, 2.0);
  within("double support", o.double_support_s, 0.0, 0.5 * o.steps.step_period_s);
  within("step change vx", o.step_change.vx, 0.001, 1.0);
  within("step change vy", o.step_change.vy, 0.001, 1.0);
  within("step change omega", o.step_change.omega, 0.001, 5.0);
  within("torso height", o.torso_height, 0.2, 0.34);
  within("step height", o.step_height, 0.0, 0.06);
  within("start time", o.start_s, 0.1, 10.0);
  within("shift time", o.shift_s, 0.05, o.start_s);
  within("stop time", o.stop_s, o.shift_s, 10.0);
  within("zmp forward", o.zmp_forward, -0.04, 0.08);
  within("preview time", o.preview_s, 0.2, 5.0);
  within("gyro keep", o.gyro_keep, 0.0, 0.99);
  within("gyro pitch gain", o.gyro_pitch_gain, 0.0, 1.0);
  within("gyro roll gain", o.gyro_roll_gain, 0.0, 1.0);
  within("step gain", o.step_gain, 0.0, 3.0);
  within("dcm dead band", o.dcm_dead_band, 0.0, 0.1);
  within("max step shift", o.max_step_shift, 0.0, 0.1);
  within("measurement delay", o.measurement_delay_s, 0.0, 0.2);
  within("command lead", o.command_lead_s, 0.0, 0.2);
  within("swing lead", o.swing_lead_s, 0.0, 0.2);
  within("touchdown load", o.touchdown_load, 0.05, 0.95);
  within("earliest touchdown", o.earliest_touchdown, 0.0, 1.0);
  within("latest touchdown", o.latest_touchdown_s, 0.0, 0.5);
}

}  // namespace naowalk::control
