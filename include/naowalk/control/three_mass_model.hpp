#pragma once
// The robot's centre of mass from where its torso and soles are: the upper body (torso, head,
// arms) as one mass fixed in the torso frame, each leg as one mass halfway between the torso
// origin and its sole, moved by a fixed offset in the torso frame (the bent knee's; mirrored in y
// for the right leg). Horizontal positions in any one ground-aligned frame.

#include "naowalk/common/types.hpp"

namespace naowalk::control {

struct ThreeMassModel {
  double total = 1.0;                     // kg
  double leg = 0.0;                       // kg, each leg; 0: the torso carries all the mass
  Vec3 p_torso_upper_com = Vec3::Zero();  // m, the upper body's centre of mass, torso frame
  Vec3 p_leg_com_offset = Vec3::Zero();   // m, the left leg's mass from its midpoint, torso frame

  double Upper() const { return total - 2.0 * leg; }
};

// Throws InputError for a total <= 0 or legs outside [0, total / 2).
void Validate(const ThreeMassModel& model);

// The centre of mass over the ground (x, y) of the torso at p_torso (x, y) turned by R_torso, with
// the soles at p_left and p_right.
Vec2 CenterOfMass(const ThreeMassModel& model, const Vec2& p_torso, const Mat3& R_torso,
                  const Vec2& p_left, const Vec2& p_right);

// The torso position (x, y) whose centre of mass is at com: CenterOfMass solved for p_torso.
Vec2 TorsoForCenterOfMass(const ThreeMassModel& model, const Vec2& com, const Mat3& R_torso,
                          const Vec2& p_left, const Vec2& p_right);

// The centre of mass's height for the torso origin torso_height above the soles, upright, m.
double CenterOfMassHeight(const ThreeMassModel& model, double torso_height);

}  // namespace naowalk::control
