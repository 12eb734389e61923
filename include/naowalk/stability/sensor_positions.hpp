#pragma once
// Where the 8 force sensors are, seen from the support foot (paper §4.2, Algorithm 4).

#include <array>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// Every FSR in the support-sole frame S, in kFsrNames order, m: the support foot's four sensors at
// their kFsrPositionsInSole positions (z = 0), the swing foot's four carried from its own sole
// frame by X_S_swing, the pose of the swing-foot sole frame in S (sole = ankle frame moved
// kFootHeight down). X_S_swing comes from forward kinematics of the reference or of the measured
// angles: the caller chooses (§4.3).
std::array<Vec3, kFsrCount> SensorPositions(Foot support, const Iso3& X_S_swing);

}  // namespace naowalk::stability
