#pragma once
// The robot's mass split the way a three-mass walking model needs it: each leg (every link from
// its HipYawPitch down) and the rest (torso, head, arms), whose centre of mass is given in the
// torso frame with the upper body in its neutral pose; and where the left leg's centre of mass
// lies from the midpoint of the torso origin and its sole in the standing pose (torso 0.30 m
// over the soles, model::StandingLegAngles): the bent knee puts it ahead of that line.

#include "naowalk/common/types.hpp"
#include "naowalk/model/urdf_model.hpp"

namespace naowalk::model {

struct MassSplit {
  double total = 0.0;                     // kg
  double leg = 0.0;                       // kg, one leg (the mean of the two)
  Vec3 p_torso_upper_com = Vec3::Zero();  // m, the rest's centre of mass in the torso frame
  Vec3 p_leg_com_offset = Vec3::Zero();   // m, torso frame (the right leg's mirrored in y)
};

// From the URDF's inertials. Throws InputError when the model lacks the torso link or the NAO's
// HipYawPitch joints.
MassSplit SplitMass(const UrdfModel& model);

}  // namespace naowalk::model
