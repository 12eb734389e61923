#pragma once
// Inverse kinematics of the NAO's lower body (paper §3.2.2-3.3): torso and swing sole poses in
// the support sole frame S -> the 12 leg angles, solved on the 11-variable foot-to-foot chain
// (both HipYawPitch joints share one variable). This is the 50 Hz solve of the walk controller.

#include <array>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"
#include "naowalk/ik/chain_ik_problem.hpp"
#include "naowalk/ik/ik_method.hpp"
#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"
#include "naowalk/kinematics/nao_legs.hpp"

namespace naowalk::ik {

// A solve's outcome. q holds both HipYawPitch entries equal; with joint limits on (LM) it lies
// inside kinematics::LegJointLimits(). residual is the final |W (p(q) - p_d)| (eq. 62 stacked
// 14-vector: m and quaternion units; W = IkOptions::weights, all 1 by default).
struct IkResult {
  IkStatus status = IkStatus::kMaxIterations;
  int iterations = 0;
  double residual = 0.0;
  LegAngles q = LegAngles::Zero();  // rad
};

// Owns the workspaces of both support feet' problems. Solve reuses them: one object per thread.
class FootToFootIk {
 public:
  // Builds both foot-to-foot problems and their joint boxes; nothing is allocated later.
  FootToFootIk();

  // Finds leg angles with FootToFootFk(support, q) = (X_S_torso_target, X_S_swing_target).
  // q_warm is the initial guess (the shared HipYawPitch starts at the mean of its two entries).
  // Throws InputError for non-finite inputs or target rotations that are not rotations;
  // numerical failure is reported in the status. Never allocates.
  IkResult Solve(Foot support, const Iso3& X_S_torso_target, const Iso3& X_S_swing_target,
                 const LegAngles& q_warm, IkMethod method, const IkOptions& options);

 private:
  using Problem = ChainIkProblem<2, kinematics::kFootToFootVariableCount>;
  std::array<Problem, 2> problems_;  // by support foot
  std::array<JointBox<kinematics::kFootToFootVariableCount>, 2> limits_;
};

}  // namespace naowalk::ik
