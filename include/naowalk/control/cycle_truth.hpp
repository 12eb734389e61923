#pragma once
// What the robot's world knows exactly at one controller cycle, in that cycle's support-sole
// frame S: the quantities every estimate of the cycle record is compared with.

#include "naowalk/common/types.hpp"

namespace naowalk::control {

struct CycleTruth {
  Iso3 X_W_torso = Iso3::Identity();  // torso pose in the world
  Vec3 p_S_torso = Vec3::Zero();      // torso position, m
  Vec3 p_S_swing = Vec3::Zero();      // the other (moving) sole's position, m
  bool cop_valid = false;             // any contact force at all
  Vec2 cop_S = Vec2::Zero();          // contact CoP of both feet, m
  Vec2 zmp_S = Vec2::Zero();          // ZMP from the contact wrench, m
  bool margin_valid = false;          // a support polygon of >= 3 corners and a CoP exist
  double margin_m = 0.0;              // contact CoP to the edge of the soles in contact, m
};

}  // namespace naowalk::control
