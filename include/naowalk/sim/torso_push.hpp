#pragma once
// An external push on the torso: a constant horizontal force over an interval, applied at the
// torso's centre of mass in the simulation (a test of balance; the robot does not know of it).

#include <span>
#include <string_view>

#include "naowalk/common/types.hpp"

namespace naowalk::sim {

struct TorsoPush {
  double t_s = 0.0;             // s of simulated time the push starts
  Vec2 force_W = Vec2::Zero();  // N, world frame
  double duration_s = 0.1;      // s; the impulse is force x duration
};

// The sum of the pushes acting at simulated time t (t_s <= t < t_s + duration_s), N, world frame.
Vec3 PushForceAt(std::span<const TorsoPush> pushes, double t);

// Parses "T:FX,FY[:DURATION]" (walk time T in s, force in N, duration in s, default 0.1).
// Throws InputError naming `flag` and the expected form for anything else, a negative T, a
// non-finite number or a duration outside (0, 5] s.
TorsoPush ParsePush(std::string_view text, std::string_view flag);

}  // namespace naowalk::sim
