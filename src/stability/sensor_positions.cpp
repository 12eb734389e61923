#include "naowalk/stability/sensor_positions.hpp"

namespace naowalk::stability {

std::array<Vec3, kFsrCount> SensorPositions(Foot support, const Iso3& X_S_swing) {
  std::array<Vec3, kFsrCount> p_S_sensors;
  const int support_offset = FsrOffset(support);
  const int swing_offset = FsrOffset(Other(support));
  for (int k = 0; k < kFsrPerFoot; ++k) {
    const auto& support_xy = kFsrPositionsInSole[support_offset + k];
    const auto& swing_xy = kFsrPositionsInSole[swing_offset + k];
    p_S_sensors[support_offset + k] = Vec3(support_xy[0], support_xy[1], 0.0);
    p_S_sensors[swing_offset + k] = X_S_swing * Vec3(swing_xy[0], swing_xy[1], 0.0);
  }
  return p_S_sensors;
}

}  // namespace naowalk::stability
