#pragma once
// Numerical blow-up of the physics: after each step the world is checked for non-finite state, a
// speed no NAO reaches, or a link deep in the ground, and the walk stops with the reason instead
// of logging nonsense.

#include <stdexcept>
#include <string>

#include "naowalk/sim/bullet_world.hpp"

namespace naowalk::sim {

// Bounds past which a state is a blow-up, not motion. The NAO's joints reach about 8 rad/s and a
// falling NAO about 3 m/s; the contact solver keeps a resting contact within a millimetre or so of
// the surface.
struct DivergenceLimits {
  double max_joint_speed = 200.0;  // rad/s
  double max_link_speed = 50.0;    // m/s, the base's linear speed
  double max_penetration = 0.02;   // m, depth of a contact point in the ground
};

// Thrown by NaoSim::Advance; what() is "simulation diverged at t = T s: REASON".
class SimulationDiverged : public std::runtime_error {
 public:
  SimulationDiverged(double time_s, const std::string& reason);
  double TimeS() const { return time_s_; }

 private:
  double time_s_;
};

// Why the world's state after its last step is a blow-up (a non-finite base pose, base velocity,
// joint angle or speed; a speed or a contact depth beyond the limits), or "" when it is not.
std::string DivergenceReason(const BulletWorld& world, const DivergenceLimits& limits);

// Throws InputError naming the limit when one is not > 0.
void Validate(const DivergenceLimits& limits);

}  // namespace naowalk::sim
