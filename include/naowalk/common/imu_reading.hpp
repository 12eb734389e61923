#pragma once
// One reading of a torso inertial unit: gyroscope and accelerometer in the IMU's own frame.

#include "naowalk/common/types.hpp"

namespace naowalk {

struct ImuReading {
  double t_s = 0.0;           // s on the robot's clock, when the sample was taken
  Vec3 gyro = Vec3::Zero();   // angular velocity, rad/s, IMU frame
  Vec3 accel = Vec3::Zero();  // specific force a - g, m/s^2, IMU frame (+9.81 z at rest)
};

}  // namespace naowalk
