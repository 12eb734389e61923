#include "balance_settings.hpp"

#include <array>
#include <cstdlib>
#include <utility>

#include "naowalk/common/error.hpp"

namespace naowalk::app {

namespace {

using Field = double control::BalanceOptions::*;
using StepField = double control::FootstepOptions::*;
using ChangeField = double control::WalkCommand::*;

// A settable field: of the options themselves, of their footstep planner's or of the command's
// largest change per step.
struct Setting {
  const char* name;
  Field field = nullptr;
  StepField step_field = nullptr;
  ChangeField change_field = nullptr;
};

// Timing, shape and feedback (not the script, limits or masses).
constexpr std::array<Setting, 29> kSettings{{
    {"double_support_s", &control::BalanceOptions::double_support_s},
    {"torso_height", &control::BalanceOptions::torso_height},
    {"step_height", &control::BalanceOptions::step_height},
    {"start_s", &control::BalanceOptions::start_s},
    {"shift_s", &control::BalanceOptions::shift_s},
    {"stop_s", &control::BalanceOptions::stop_s},
    {"zmp_forward", &control::BalanceOptions::zmp_forward},
    {"preview_s", &control::BalanceOptions::preview_s},
    {"gyro_keep", &control::BalanceOptions::gyro_keep},
    {"gyro_pitch_gain", &control::BalanceOptions::gyro_pitch_gain},
    {"gyro_roll_gain", &control::BalanceOptions::gyro_roll_gain},
    {"step_gain", &control::BalanceOptions::step_gain},
    {"max_step_shift", &control::BalanceOptions::max_step_shift},
    {"dcm_dead_band", &control::BalanceOptions::dcm_dead_band},
    {"measurement_delay_s", &control::BalanceOptions::measurement_delay_s},
    {"command_lead_s", &control::BalanceOptions::command_lead_s},
    {"swing_lead_s", &control::BalanceOptions::swing_lead_s},
    {"touchdown_load", &control::BalanceOptions::touchdown_load},
    {"earliest_touchdown", &control::BalanceOptions::earliest_touchdown},
    {"latest_touchdown_s", &control::BalanceOptions::latest_touchdown_s},
    {"half_width", nullptr, &control::FootstepOptions::half_width},
    {"max_forward", nullptr, &control::FootstepOptions::max_forward},
    {"max_backward", nullptr, &control::FootstepOptions::max_backward},
    {"max_sideways", nullptr, &control::FootstepOptions::max_sideways},
    {"max_turn", nullptr, &control::FootstepOptions::max_turn},
    {"min_width", nullptr, &control::FootstepOptions::min_width},
    {"step_change_vx", nullptr, nullptr, &control::WalkCommand::vx},
    {"step_change_vy", nullptr, nullptr, &control::WalkCommand::vy},
    {"step_change_omega", nullptr, nullptr, &control::WalkCommand::omega},
}};

const Setting* SettingOf(const std::string& key) {
  for (const Setting& setting : kSettings) {
    if (key == setting.name) return &setting;
  }
  return nullptr;
}

}  // namespace

bool IsBalanceSetting(const std::string& key) { return SettingOf(key) != nullptr; }

std::string BalanceSettingNames() {
  std::string names;
  for (const auto& setting : kSettings) {
    if (!names.empty()) names += ", ";
    names += setting.name;
  }
  return names;
}

void ApplyBalanceSetting(control::BalanceOptions& options, const std::string& text) {
  const std::size_t equals = text.find('=');
  const std::string key = text.substr(0, equals);
  const std::string where = "[balance] " + key + ": ";
  if (equals == std::string::npos) {
    throw InputError("--balance must be KEY=VALUE, got '" + text + "'");
  }
  const Setting* setting = SettingOf(key);
  if (setting == nullptr) {
    throw InputError("[balance] unknown key '" + key + "': expected one of " +
                     BalanceSettingNames());
  }
  const std::string value = text.substr(equals + 1);
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') {
    throw InputError(where + "must be a number, got '" + value + "'");
  }
  double& target = setting->field != nullptr        ? options.*(setting->field)
                   : setting->step_field != nullptr ? options.steps.*(setting->step_field)
                                                    : options.step_change.*(setting->change_field);
  target = number;
  try {
    control::Validate(options);
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  }
}

}  // namespace naowalk::app
