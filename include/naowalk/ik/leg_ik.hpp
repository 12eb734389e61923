#pragma once
// Inverse kinematics of one leg, torso -> sole (6 variables): the single-leg problem the
// benchmark compares with Orocos KDL, and a building block for callers that move one foot.

#include <array>

#include "naowalk/common/types.hpp"
#include "naowalk/ik/chain_ik_problem.hpp"
#include "naowalk/ik/ik_method.hpp"
#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace naowalk::ik {

// A single-leg solve's outcome; q in LegJoint order (rad), residual |p(q) - p_d| (eq. 55).
struct LegIkResult {
  IkStatus status = IkStatus::kMaxIterations;
  int iterations = 0;
  double residual = 0.0;
  kinematics::LegVector q = kinematics::LegVector::Zero();
};

// Owns the workspaces of both legs' problems. Solve reuses them: one object per thread.
class LegIk {
 public:
  // Builds both legs' problems and joint boxes.
  LegIk();

  // Finds q with LegSolePose(foot, q) = X_torso_sole_target from q_warm. Same errors and limits
  // semantics as FootToFootIk::Solve. Never allocates.
  LegIkResult Solve(Foot foot, const Iso3& X_torso_sole_target, const kinematics::LegVector& q_warm,
                    IkMethod method, const IkOptions& options);

 private:
  using Problem = ChainIkProblem<1, kJointsPerLeg>;
  std::array<Problem, 2> problems_;  // by foot
  std::array<JointBox<kJointsPerLeg>, 2> limits_;
};

}  // namespace naowalk::ik
