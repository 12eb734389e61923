#pragma once
// The NAO (H25 V5) leg model of urdf/README.md (DH legs) in metres (paper §3.2.2): the two legs
// torso -> sole and the two foot-to-foot chains support sole -> torso -> swing sole, plus the
// URDF V5 joint limits (urdf/README.md). FootHeight is 45.19 mm (kFootHeight, the V3.3+ value
// the published DH tables were verified with), not the URDF's 45.11 mm.
// Frames: torso (x forward, y left, z up); each sole frame is the AnkleRoll frame moved
// FootHeight down, parallel to the torso at the zero pose.

#include <array>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"
#include "naowalk/kinematics/dh_chain.hpp"

namespace naowalk::kinematics {

inline constexpr double kHipOffsetY = 0.050;    // m, torso to HipYawPitch, lateral
inline constexpr double kHipOffsetZ = 0.085;    // m, torso to HipYawPitch, down
inline constexpr double kThighLength = 0.100;   // m, HipPitch to KneePitch
inline constexpr double kTibiaLength = 0.1029;  // m, KneePitch to AnklePitch

// One leg's angles in LegJoint order (HipYawPitch ... AnkleRoll), rad.
using LegVector = Eigen::Matrix<double, kJointsPerLeg, 1>;

// The left / right leg of urdf/README.md in m: Base = Trans(0, +-HipOffsetY, -HipOffsetZ), six DH
// joints in LegJoint order, End = RotZ(pi) RotY(-pi/2) Trans(0, 0, -FootHeight).
DhChain LegDhChain(Foot foot);

// LegDhChain(foot) with static base/end joints; variables in LegJoint order, end effector 0 is
// the sole. Built once.
const Chain& LegChain(Foot foot);

// X_torso_sole: pose of the foot's sole frame in the torso frame for the leg angles q_leg (FK,
// eq. 53).
Iso3 LegSolePose(Foot foot, const LegVector& q_leg);

// The foot-to-foot chain of `support` (paper §3.2.2, "Combined Chain for Nao-Legs"): static base
// of the reversed support leg (eqs. 69-75), its six joints AnkleRoll ... HipYawPitch, static end
// = the torso (end effector kTorsoEndEffector), static swing-leg base, the swing HipYawPitch as an
// alias of the support HipYawPitch, the five swing joints HipRoll ... AnkleRoll, static end = the
// swing sole (end effector kSwingSoleEndEffector). Base frame: the support sole S.
// 12 joints, 11 variables. Built once.
inline constexpr int kFootToFootVariableCount = 11;
inline constexpr int kTorsoEndEffector = 0;
inline constexpr int kSwingSoleEndEffector = 1;
using FootToFootVector = Eigen::Matrix<double, kFootToFootVariableCount, 1>;  // rad
const Chain& FootToFootChain(Foot support);

// The LegAngles index of foot-to-foot chain variable `variable` (0..10): variables 0..5 are the
// support leg's AnkleRoll ... HipYawPitch, 6..10 the swing leg's HipRoll ... AnkleRoll.
int FootToFootLegIndex(Foot support, int variable);

// Chain variables from leg angles; the shared HipYawPitch is the mean of the two entries.
FootToFootVector ToFootToFootVector(Foot support, const LegAngles& q);

// Leg angles from chain variables; both HipYawPitch entries get the shared value.
LegAngles ToLegAngles(Foot support, const FootToFootVector& x);

// Poses in the support sole frame S.
struct FootToFootPoses {
  Iso3 X_S_torso;  // torso in S
  Iso3 X_S_swing;  // swing sole in S
};

// Forward kinematics of both legs relative to the support sole: X_S_torso = X_torso_S^-1 and
// X_S_swing = X_S_torso X_torso_swing. Each leg uses its own HipYawPitch entry (measured angles
// may differ slightly); for equal entries this is the foot-to-foot chain's FK.
FootToFootPoses FootToFootFk(Foot support, const LegAngles& q);

// Joint position limits (rad) and maximum velocities (rad/s) of the 12 leg joints, LegAngles
// order.
struct JointLimits {
  LegAngles lower;
  LegAngles upper;
  LegAngles max_velocity;
};

// The ros-naoqi V5 URDF values (urdf/README.md).
const JointLimits& LegJointLimits();

}  // namespace naowalk::kinematics
