#pragma once
// The only way the walk controller (paper §3.1) talks to a robot. The Bullet simulation is one
// implementation (naowalk::sim::NaoSim); a real NAO backend could be another. It lives in common
// so that both the controller and its implementations see it.

#include "naowalk/common/imu_reading.hpp"
#include "naowalk/common/nao_layout.hpp"

namespace naowalk {

class Robot {
 public:
  virtual ~Robot() = default;

  // The robot's clock, s (simulated time for the simulation).
  virtual double TimeS() const = 0;

  // The joint controllers' current setpoints of the 12 leg joints (ALMotion's "command" angles,
  // the paper's IK warm start), rad.
  virtual LegAngles ReferenceLegAngles() const = 0;

  // The 12 leg joint angles read from the encoders, rad.
  virtual LegAngles MeasuredLegAngles() const = 0;

  // The 8 FSR readings, N (order of kFsrNames).
  virtual FsrForces ReadFsrs() const = 0;

  // The torso IMU's latest reading that has reached the controller.
  virtual ImuReading ReadImu() const = 0;

  // Like ALMotion setAngles(names, angles, fractionMaxSpeed): every leg joint moves toward its
  // target at no more than speed_fraction x its maximum velocity. speed_fraction in (0, 1].
  // The two HipYawPitch targets must be equal (one motor).
  virtual void SetLegTargets(const LegAngles& targets, double speed_fraction) = 0;
};

}  // namespace naowalk
