#pragma once
// What the simulation knows exactly, published next to every estimate: torso and sole poses, the
// contact centre of pressure of each foot and of both, the ZMP from the robot's dynamics, the
// whole-body CoM and an ideal IMU. Frames: W is the world (z = 0 the ground), S a sole frame.

#include <array>
#include <span>

#include "naowalk/common/types.hpp"
#include "naowalk/sim/bullet_world.hpp"

namespace naowalk::sim {

// The ground's normal push on one foot.
struct FootContact {
  double normal_force = 0.0;    // N, sum over the foot's contact points
  int points = 0;               // contact points carrying force
  Vec3 p_W_cop = Vec3::Zero();  // centre of pressure, W, m (paper eq. 82 over the contact
                                // points); meaningful when normal_force > 0
  Vec2 p_S_cop = Vec2::Zero();  // the same point in the foot's sole frame (x, y), m
};

// An ideal IMU fixed to the torso (its frame is the URDF "imu" link).
struct ImuState {
  Quat q_W_imu = Quat::Identity();         // orientation
  Vec3 omega_imu = Vec3::Zero();           // angular velocity in the IMU frame, rad/s
  Vec3 specific_force_imu = Vec3::Zero();  // accelerometer reading a - g in the IMU frame, m/s^2
};

// The simulation's exact state after a physics step.
struct GroundTruth {
  double time_s = 0.0;  // s
  Iso3 X_W_torso = Iso3::Identity();
  std::array<Iso3, 2> X_W_sole{Iso3::Identity(), Iso3::Identity()};  // by Foot
  std::array<FootContact, 2> feet{};                                 // by Foot
  double total_normal_force = 0.0;                                   // N, both feet
  Vec3 p_W_cop = Vec3::Zero();                                       // CoP of both feet together, m
  double other_contact_force = 0.0;  // N, normal force on the other links
  double self_contact_force = 0.0;   // N, between the robot's own links
  bool zmp_valid = false;            // false while the ground carries no weight
  Vec3 p_W_zmp = Vec3::Zero();       // ZMP from the momentum rate, on z = 0, m
  Vec3 p_W_com = Vec3::Zero();       // whole-body CoM, m
  Vec3 v_W_com = Vec3::Zero();       // m/s
  Vec3 push_force_W = Vec3::Zero();  // N, the external push on the torso in the last step
  ImuState imu;
};

// Sums the contact points of one foot (those on link foot_link) into its normal force and CoP
// (eq. 82 with the contact points as sensors); p_S_cop is left zero.
FootContact SummariseFootContact(std::span<const ContactPoint> contacts, int foot_link);
// The same with the CoP also in the sole frame X_W_sole.
FootContact SummariseFootContact(std::span<const ContactPoint> contacts, int foot_link,
                                 const Iso3& X_W_sole);

// The zero-moment point on the ground plane z = 0 from the rate of change of the robot's linear
// momentum dP_W (N) and of its angular momentum about the world origin dL_W (N m): the contact
// wrench is f = dP - m g, tau_O = dL - p_com x m g, and the ZMP is where the moment of that
// wrench has no horizontal part, p = (-tau_y / f_z, tau_x / f_z, 0). Returns false (and leaves
// p_W_zmp) when f_z <= 0 (no weight on the ground).
bool ZmpFromMomentumRate(double mass, double gravity, const Vec3& p_W_com, const Vec3& dP_W,
                         const Vec3& dL_W, Vec3& p_W_zmp);

}  // namespace naowalk::sim
