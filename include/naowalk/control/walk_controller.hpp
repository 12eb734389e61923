#pragma once
// The open-loop 50 Hz walk controller of paper §3.1: every cycle it reads the robot's reference
// joint angles, samples the LIPM trajectory, solves IK with those angles as the initial guess and
// sends the solution as the new joint targets; then it measures the stability margin (§4.2).

#include <array>

#include "naowalk/common/imu_reading.hpp"
#include "naowalk/common/robot.hpp"
#include "naowalk/control/controller_options.hpp"
#include "naowalk/kinematics/nao_legs.hpp"
#include "naowalk/lipm/walk_plan.hpp"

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
  bool ik_ok = false;                        // solution within ControllerOptions::accept: sent
  kinematics::FootToFootPoses measured_fk;   // FK of q_measured: torso and swing as measured
  FsrForces fsr = FsrForces::Zero();         // N
  std::array<Vec3, kFsrCount> sensor_positions_S{};  // sensors placed by FK (Algorithm 4), m
  // CoP, AoS, margin (support-sole frame); status kNotMeasured when measuring is off.
  stability::StabilityResult stability{};
  CycleTiming timing;
  int ik_failures = 0;  // failed solves so far in this walk
};

class WalkController {
 public:
  // q_start: the angles the robot stands in at t = 0 (from CheckPlan); the first cycle's fallback.
  WalkController(const lipm::WalkPlan& plan, const ControllerOptions& options,
                 const LegAngles& q_start);

  // Runs one cycle at walk time t (s since the walk's start) and returns its record.
  const CycleRecord& Cycle(Robot& robot, double t);

 private:
  const lipm::WalkPlan& plan_;
  ControllerOptions options_;
  ik::FootToFootIk ik_;
  LegAngles last_good_;
  CycleRecord record_;
};

}  // namespace naowalk::control
