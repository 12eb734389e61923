#include "naowalk/kinematics/nao_legs.hpp"

#include <numbers>

#include "naowalk/common/error.hpp"
#include "naowalk/kinematics/chain_reversal.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"

namespace naowalk::kinematics {
namespace {

constexpr double kPi = std::numbers::pi;

Chain BuildFootToFootChain(Foot support) {
  Chain chain;
  AppendDhChain(ReverseDhChain(LegDhChain(support)), {}, chain);  // variables 0..5
  chain.AddEndEffector();                                         // torso
  // The swing HipYawPitch drives nothing new: alias of the support HipYawPitch (variable 5).
  const std::array<int, kJointsPerLeg> alias_of = {5, -1, -1, -1, -1, -1};
  AppendDhChain(LegDhChain(Other(support)), alias_of, chain);  // variables 6..10
  chain.AddEndEffector();                                      // swing sole
  return chain;
}

}  // namespace

DhChain LegDhChain(Foot foot) {
  const bool left = foot == Foot::kLeft;
  DhChain chain;
  chain.base = Iso3(Eigen::Translation3d(0.0, left ? kHipOffsetY : -kHipOffsetY, -kHipOffsetZ));
  chain.joints = {
      {0.0, left ? -3.0 * kPi / 4.0 : -kPi / 4.0, 0.0, -kPi / 2.0},  // HipYawPitch
      {0.0, -kPi / 2.0, 0.0, left ? kPi / 4.0 : -kPi / 4.0},         // HipRoll
      {0.0, kPi / 2.0, 0.0, 0.0},                                    // HipPitch
      {-kThighLength, 0.0, 0.0, 0.0},                                // KneePitch
      {-kTibiaLength, 0.0, 0.0, 0.0},                                // AnklePitch
      {0.0, -kPi / 2.0, 0.0, 0.0},                                   // AnkleRoll
  };
  chain.end =
      Iso3(Eigen::AngleAxisd(kPi, Vec3::UnitZ()) * Eigen::AngleAxisd(-kPi / 2.0, Vec3::UnitY()) *
           Eigen::Translation3d(0.0, 0.0, -kFootHeight));
  return chain;
}

const Chain& LegChain(Foot foot) {
  static const Chain left = ToChain(LegDhChain(Foot::kLeft));
  static const Chain right = ToChain(LegDhChain(Foot::kRight));
  return foot == Foot::kLeft ? left : right;
}

Iso3 LegSolePose(Foot foot, const LegVector& q_leg) {
  const Chain& chain = LegChain(foot);
  ChainData data;
  ForwardKinematics(chain, q_leg, data);
  return EndEffectorPose(chain, data, 0);
}

const Chain& FootToFootChain(Foot support) {
  static const Chain left = BuildFootToFootChain(Foot::kLeft);
  static const Chain right = BuildFootToFootChain(Foot::kRight);
  return support == Foot::kLeft ? left : right;
}

int FootToFootLegIndex(Foot support, int variable) {
  RequireInput(variable >= 0 && variable < kFootToFootVariableCount, "foot-to-foot variable",
               "in [0, 10]", variable);
  if (variable < kJointsPerLeg) {
    return LegOffset(support) + (kJointsPerLeg - 1 - variable);
  }
  return LegOffset(Other(support)) + 1 + (variable - kJointsPerLeg);
}

FootToFootVector ToFootToFootVector(Foot support, const LegAngles& q) {
  FootToFootVector x;
  for (int k = 0; k < kFootToFootVariableCount; ++k) {
    x(k) = q(FootToFootLegIndex(support, k));
  }
  x(kJointsPerLeg - 1) =
      0.5 * (q(LegOffset(Foot::kLeft) + kHipYawPitch) + q(LegOffset(Foot::kRight) + kHipYawPitch));
  return x;
}

LegAngles ToLegAngles(Foot support, const FootToFootVector& x) {
  LegAngles q;
  for (int k = 0; k < kFootToFootVariableCount; ++k) {
    q(FootToFootLegIndex(support, k)) = x(k);
  }
  q(LegOffset(Other(support)) + kHipYawPitch) = x(kJointsPerLeg - 1);
  return q;
}

FootToFootPoses FootToFootFk(Foot support, const LegAngles& q) {
  const Foot swing = Other(support);
  const Iso3 X_torso_S = LegSolePose(support, q.segment<kJointsPerLeg>(LegOffset(support)));
  const Iso3 X_torso_swing = LegSolePose(swing, q.segment<kJointsPerLeg>(LegOffset(swing)));
  FootToFootPoses poses;
  poses.X_S_torso = X_torso_S.inverse();
  poses.X_S_swing = poses.X_S_torso * X_torso_swing;
  return poses;
}

const JointLimits& LegJointLimits() {
  static const JointLimits limits = [] {
    JointLimits l;
    // ros-naoqi V5 URDF (urdf/README.md), LegAngles order.
    l.lower << -1.14529, -0.379435, -1.53589, -0.0923279, -1.18944, -0.397761,  //
        -1.14529, -0.79046, -1.53589, -0.0923279, -1.1863, -0.768992;
    l.upper << 0.740718, 0.79046, 0.48398, 2.11255, 0.922581, 0.768992,  //
        0.740718, 0.379435, 0.48398, 2.11255, 0.932006, 0.397761;
    l.max_velocity << 4.16174, 4.16174, 6.40239, 6.40239, 6.40239, 4.16174,  //
        4.16174, 4.16174, 6.40239, 6.40239, 6.40239, 4.16174;
    return l;
  }();
  return limits;
}

}  // namespace naowalk::kinematics
