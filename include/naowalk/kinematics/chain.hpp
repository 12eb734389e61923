#pragma once
// A kinematic chain (paper §3.2.1-3.2.2): a base frame followed by joints, each giving the pose of
// its frame in the previous one. Three joint types:
//  - revolute: a DH joint (eq. 52) with its own variable q_k;
//  - static:   a constant transform (a base, end or connecting transform), no variable;
//  - alias:    a DH joint that takes the variable of an earlier joint (the NAO's two
//              HipYawPitch joints are one motor); its Jacobian column adds to that variable's.
// End effectors mark the frame after a given number of joints, so one chain can carry an
// intermediate end effector (the torso of the foot-to-foot chain) and a final one.
// The chain is a constant model; algorithms fill a separate ChainData (forward_kinematics.hpp).
// Storage is fixed-capacity: building and evaluating a chain never allocates.

#include <array>

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/dh.hpp"

namespace naowalk::kinematics {

inline constexpr int kMaxChainJoints = 24;     // joints of every type
inline constexpr int kMaxChainVariables = 12;  // independent joint variables
inline constexpr int kMaxEndEffectors = 2;

// The three joint types described above.
enum class JointType { kRevolute, kStatic, kAlias };

// One joint of a chain. Which fields are used depends on type.
struct ChainJoint {
  JointType type = JointType::kStatic;
  DhParameters dh;                    // revolute, alias
  double cos_alpha = 1.0;             // cos(dh.alpha), revolute and alias
  double sin_alpha = 0.0;             // sin(dh.alpha), revolute and alias
  Iso3 transform = Iso3::Identity();  // static: pose of this joint's frame in the previous one
  int variable = -1;                  // revolute, alias: index into the variable vector q
};

// The chain model: joints in order from the base, its variable count and end effectors.
class Chain {
 public:
  // Appends a revolute DH joint with a new variable; returns that variable's index.
  // Throws InputError when the chain is full.
  int AddRevolute(const DhParameters& dh);

  // Appends a DH joint driven by the existing variable `variable` (an alias joint).
  // Throws InputError when the chain is full or the variable does not exist.
  void AddAlias(const DhParameters& dh, int variable);

  // Appends a static joint: X_prev_this is the constant pose of its frame in the previous frame.
  void AddStatic(const Iso3& X_prev_this);

  // Declares the frame after every joint added so far an end effector; returns its index.
  int AddEndEffector();

  int joint_count() const { return joint_count_; }
  int variable_count() const { return variable_count_; }
  int end_effector_count() const { return end_effector_count_; }
  const ChainJoint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  // Number of joints in front of end effector k (its frame is the one after joint count-1).
  int end_effector_joint_count(int k) const {
    return end_effector_joint_counts_[static_cast<std::size_t>(k)];
  }

 private:
  ChainJoint& Append(JointType type);

  std::array<ChainJoint, kMaxChainJoints> joints_{};
  std::array<int, kMaxEndEffectors> end_effector_joint_counts_{};
  int joint_count_ = 0;
  int variable_count_ = 0;
  int end_effector_count_ = 0;
};

}  // namespace naowalk::kinematics
