#pragma once
// p(q) = p_d for the end effectors of a kinematics::Chain: the residual stacks, per end effector,
// eq. 55's [o - o_d; r - r_d] (eq. 62 for two end effectors), the Jacobian stacks eq. 61's pose
// Jacobians (eq. 63). r(q) is first mapped onto the target's hemisphere (AlignedQuaternion), so
// the residual never jumps by a quaternion sign flip and the Jacobian uses the same sign.

#include <array>

#include "naowalk/common/error.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"
#include "naowalk/kinematics/forward_kinematics.hpp"
#include "naowalk/kinematics/jacobian.hpp"
#include "naowalk/kinematics/quaternion.hpp"

namespace naowalk::ik {

// The IkProblem of kEffectors end effectors of a Chain with kVariables variables.
template <int kEffectors, int kVariables>
class ChainIkProblem {
 public:
  static constexpr int kVars = kVariables;
  static constexpr int kRows = 7 * kEffectors;
  using Vars = Eigen::Matrix<double, kVars, 1>;
  using Residual = Eigen::Matrix<double, kRows, 1>;
  using Jacobian = Eigen::Matrix<double, kRows, kVars>;

  // chain must outlive the problem and have kEffectors end effectors and kVars variables
  // (InputError otherwise). Targets start at the identity pose.
  explicit ChainIkProblem(const kinematics::Chain& chain) : chain_(&chain) {
    RequireInput(chain.variable_count() == kVars, "chain variable count", "the problem's",
                 chain.variable_count());
    RequireInput(chain.end_effector_count() == kEffectors, "chain end effector count",
                 "the problem's", chain.end_effector_count());
    for (int k = 0; k < kEffectors; ++k) {
      SetTarget(k, Iso3::Identity());
    }
  }

  // The desired pose of end effector k in the chain's base frame.
  void SetTarget(int k, const Iso3& X_base_target) {
    target_[static_cast<std::size_t>(k)] = kinematics::ToPoseVector(X_base_target);
  }

  // Scales each residual row (and its Jacobian row): the solve then minimises |W (p(x) - p_d)|.
  // All ones (the paper's unweighted problem) until set; every weight must be > 0.
  void SetRowWeights(const Residual& weights) {
    RequireInput((weights.array() > 0.0).all() && weights.allFinite(), "IK row weights",
                 "finite and > 0", weights.minCoeff());
    weights_ = weights;
  }

  // Moves to x; e = W (p(x) - p_d); returns |e|.
  double Evaluate(const Vars& x, Residual& e) {
    kinematics::ForwardKinematics(*chain_, x, data_);
    for (int k = 0; k < kEffectors; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const Iso3 X = kinematics::EndEffectorPose(*chain_, data_, k);
      const Vec4 r_target = target_[kk].template tail<4>();
      r_[kk] =
          kinematics::AlignedQuaternion(kinematics::QuaternionFromRotation(X.linear()), r_target);
      e.template segment<3>(7 * k) = X.translation() - target_[kk].template head<3>();
      e.template segment<4>(7 * k + 3) = r_[kk] - r_target;
    }
    e.array() *= weights_.array();
    return e.norm();
  }

  // de/dx at the x of the last Evaluate (weighted rows).
  void ComputeJacobian(Jacobian& J) const {
    for (int k = 0; k < kEffectors; ++k) {
      kinematics::PoseJacobian(*chain_, data_, k, r_[static_cast<std::size_t>(k)],
                               J.template middleRows<7>(7 * k));
    }
    J = weights_.asDiagonal() * J;
  }

 private:
  const kinematics::Chain* chain_;
  kinematics::ChainData data_;
  std::array<kinematics::PoseVector, kEffectors> target_;
  std::array<Vec4, kEffectors> r_;
  Residual weights_ = Residual::Ones();  // r(x) of the last Evaluate, sign-aligned with the target
};

}  // namespace naowalk::ik
