#pragma once
// A standing pose by planar leg geometry: feet straight below the hips, soles flat and parallel
// to the torso, knees bent so that the torso frame is a given height above the soles. Exact for
// that pose (hip roll, ankle roll and HipYawPitch stay 0).

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/sim/urdf_model.hpp"

namespace naowalk::sim {

// Leg angles (LegAngles order) putting the torso origin torso_height (m) above both soles.
// Lengths come from the model's joint origins (hip offset z, thigh, tibia, foot height). Throws
// InputError when the model lacks the NAO leg joints or the height cannot be reached.
LegAngles StandingLegAngles(const UrdfModel& model, double torso_height);

}  // namespace naowalk::sim
