#pragma once
// One placement of a sole on the ground.

#include "naowalk/common/types.hpp"

namespace naowalk::lipm {

// A sole put down on the ground: which foot, where (sole position, world frame W of WalkPlan,
// z = 0) [m], the walk time at which it lands [s] (0 for the two soles of the start pose), and
// its heading [rad] (0 in the paper's straight walk).
struct Footstep {
  Foot foot = Foot::kLeft;
  Vec3 p_W = Vec3::Zero();
  double t_land = 0.0;
  double yaw = 0.0;
};

}  // namespace naowalk::lipm
