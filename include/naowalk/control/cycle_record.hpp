#pragma once
// What one cycle of a walk controller computed: the record every observer (log, video,
// statistics) reads, whichever controller made it.

#include <array>

#include "naowalk/common/imu_reading.hpp"
#include "naowalk/common/nao_layout.hpp"
#include "naowalk/control/pose_tolerance.hpp"
#include "naowalk/ik/foot_to_foot_ik.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "naowalk/stability/stability_margin.hpp"

namespace naowalk::control {

// Wall-clock cost of one cycle's parts, µs (zero when ControllerOptions::time_cycles is off).
struct CycleTiming {
  double lipm_us = 0.0;
  double ik_us = 0.0;
  double measure_us = 0.0;
  double cycle_us = 0.0;
};

// Everything one cycle computed; the walk publishes it.
struct CycleRecord {
  lipm::WalkSample sample;                   // the trajectory at this cycle's time
  kinematics::FootToFootPoses desired;       // p_d, eq. 81 (support-sole frame)
  LegAngles q_warm = LegAngles::Zero();      // reference angles read first: the IK guess, rad
  LegAngles q_command = LegAngles::Zero();   // targets sent (last good ones on IK failure), rad
  LegAngles q_measured = LegAngles::Zero();  // encoder angles at the start of the cycle, rad
  ImuReading imu;                            // the torso IMU, read with the encoders
  ik::IkResult ik{};                         // this cycle's solve
  PoseErrors ik_errors;                      // FK of the solution vs p_d
  bool ik_ok = false;                        // converged or within ControllerOptions::accept: sent
  kinematics::FootToFootPoses measured_fk;   // FK of q_measured: torso and swing as measured
  FsrForces fsr = FsrForces::Zero();         // N
  std::array<Vec3, kFsrCount> sensor_positions_S{};  // sensors placed by FK (Algorithm 4), m
  // CoP, AoS, margin (support-sole frame); status kNotMeasured when measuring is off.
  stability::StabilityResult stability{};
  CycleTiming timing;
  int ik_failures = 0;        // failed solves so far in this walk
  double step_start_t = 0.0;  // s, walk time at which the current step began
  int step_count = 0;         // steps in the whole walk
};

// The stability of a cycle that did not measure: no CoP and no margin (NaN, as for kNoForce), no
// force, nothing on the ground, an empty hull.
const stability::StabilityResult& UnmeasuredStability();

}  // namespace naowalk::control
