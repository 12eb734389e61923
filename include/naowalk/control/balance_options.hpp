#pragma once
// Settings of the closed-loop balance walk (balance_controller.hpp). Defaults and where they come
// from are next to each field; README.md ("The balance walk") gives the sources.

#include <string_view>
#include <vector>

#include "naowalk/control/footstep_planner.hpp"
#include "naowalk/control/three_mass_model.hpp"
#include "naowalk/control/walk_command.hpp"

namespace naowalk::control {

struct BalanceOptions {
  // The scripted commands; the walk then closes its stance and stands.
  std::vector<CommandSegment> script{{8, {0.1, 0.0, 0.0}}};
  CommandLimits limits{};
  FootstepOptions steps{};         // step period 0.25 s: the cadence of every fast NAO walk
  double double_support_s = 0.03;  // s of each step with both soles down (most NAO walks use ~0)
  // The command changes by at most this much per step, from rest at the start and to rest at
  // the end: NAO walks ramp their speed up. Forward 0.1 m/s per 0.25 s step is 0.4 m/s^2, which
  // the LIPM (eq. 14) carries with the ZMP a * zc / g = 12 mm from the CoM, far inside the front
  // FSRs 70 mm ahead of the ankle; sideways 0.05 m/s (0.2 m/s^2), turning 0.25 rad/s (1 rad/s^2).
  WalkCommand step_change{0.1, 0.05, 0.25};
  ThreeMassModel masses{};     // the robot's (the app takes them from the URDF)
  double torso_height = 0.30;  // m, the cart's height (the paper's zc; hips about 0.215 m)
  double step_height = 0.02;   // m, swing sole's peak lift (NAO walks lift 1.5-2.5 cm)
  double start_s = 0.8;        // s standing before the first step; the last shift_s of it moves
  double shift_s = 0.4;        //   the ZMP from between the soles onto the first support sole
  double stop_s = 1.0;         // s after the closing step: the ZMP back between the soles, still
  double zmp_forward = 0.01;   // m, reference ZMP ahead of the ankle (the sole's middle is 33 mm)
  double preview_s = 1.0;      // s of reference seen ahead by the preview controller

  // Feedback on the measured signals (0 switches a term off).
  double gyro_keep = 0.6;         // share of the filtered gyro kept per 10 ms (rUNSWift 0.6-0.8)
  double gyro_pitch_gain = 0.05;  // rad of support AnklePitch per rad/s of pitch rate
  double gyro_roll_gain = 0.05;   // rad of support AnkleRoll per rad/s of roll rate
  double step_gain = 1.0;         // share of the predicted capture-point error put into the step
  double max_step_shift = 0.04;   // m, the largest such shift along each axis
  // The new support sole at a support exchange: where the encoders' kinematics put the landed
  // sole (true), or where it was sent (false: the plan goes on as if every step landed on it).
  bool measured_landing = true;
  double dcm_dead_band = 0.04;  // m of capture-point error left to the ankles (walking alone
                                // shows up to 3-4 cm: the swing leg's inertia, the drives' lag)
  double measurement_delay_s = 0.04;  // s the encoders lag the commands (NAO: 36-48 ms)
  double command_lead_s = 0.03;  // s the torso target is sent ahead of the plan, against that lag
  double swing_lead_s = 0.03;    // s the swing sole's target is sent ahead
  double touchdown_load = 0.4;   // share of the FSR total on the swing sole that ends its swing
  double earliest_touchdown = 0.75;  // share of single support before the FSRs may end it
  double latest_touchdown_s = 0.06;  // s the swing may wait past its time for the sole to load
};

// Throws InputError naming the setting for a value out of range.
void Validate(const BalanceOptions& options);

// The settings for the robot profile `robot` ("nao" or "ideal"). The defaults above are those of
// rigid soles (the ideal robot); the nao stands on its FSR pads, and its own settings answer what
// its walks show there (README, "The balance walk").
void ApplyRobotSettings(std::string_view robot, BalanceOptions& options);

}  // namespace naowalk::control
