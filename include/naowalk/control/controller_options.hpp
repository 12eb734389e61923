#pragma once
// Settings of the 50 Hz walk controller (paper §3.1, §4.3).

#include "naowalk/control/pose_tolerance.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"
#include "naowalk/ik/ik_method.hpp"
#include "naowalk/stability/sensor_positions.hpp"
#include "naowalk/stability/stability_margin.hpp"

namespace naowalk::control {

// Which joint angles place the moving foot's sensors (paper §4.3, Figure 12).
enum class AngleSource { kReference, kSensor };

// The walk's IK settings: the paper's solver options with joint limits on, and a low weight
// (0.05) on the swing sole's orientation so that, where the limits bind, positions stay exact
// and the lifted foot tilts instead (see pose_tolerance.hpp).
ik::IkOptions WalkIkOptions();

struct ControllerOptions {
  double cycle_s = 0.02;                                       // control period, s (50 Hz)
  ik::IkMethod ik_method = ik::IkMethod::kLevenbergMarquardt;  // paper's best solver (§4.5)
  ik::IkOptions ik = WalkIkOptions();                          // solver parameters
  PoseTolerance accept{};  // a solution within this of p_d is sent (otherwise: IK failure)
  double speed_fraction =
      0.5;              // ALMotion fractionMaxSpeed in (0, 1] (walks from 0.5 to 1 in Bullet)
  bool measure = true;  // compute CoP, AoS and margin every cycle (§4.5, Figure 21)
  AngleSource angles = AngleSource::kReference;  // the paper's choice for §4.4 (§4.3)
  stability::MeasureOptions stability{};         // z_eps 1 cm, filtered (the paper's choices)
  bool time_cycles =
      true;  // measure wall-clock µs per cycle part (the one non-deterministic output)
};

// Throws InputError for an option out of range (speed_fraction in (0, 1], cycle_s > 0, z_eps > 0).
void Validate(const ControllerOptions& options);

}  // namespace naowalk::control
