#include "naowalk/ik/foot_to_foot_ik.hpp"

#include "input_checks.hpp"
#include "naowalk/ik/solve.hpp"

namespace naowalk::ik {
namespace {

constexpr int kVars = kinematics::kFootToFootVariableCount;

JointBox<kVars> FootToFootLimits(Foot support) {
  const kinematics::JointLimits& limits = kinematics::LegJointLimits();
  JointBox<kVars> box;
  for (int k = 0; k < kVars; ++k) {
    const int leg_index = kinematics::FootToFootLegIndex(support, k);
    box.lower(k) = limits.lower(leg_index);
    box.upper(k) = limits.upper(leg_index);
  }
  // The shared HipYawPitch must respect both legs' limits.
  const int swing_hyp = LegOffset(Other(support)) + kHipYawPitch;
  box.lower(kJointsPerLeg - 1) = std::max(box.lower(kJointsPerLeg - 1), limits.lower(swing_hyp));
  box.upper(kJointsPerLeg - 1) = std::min(box.upper(kJointsPerLeg - 1), limits.upper(swing_hyp));
  return box;
}

// The 14 row weights of eq. 62's stacked residual from the four block weights.
Eigen::Matrix<double, 14, 1> RowWeights(const TaskWeights& w) {
  Eigen::Matrix<double, 14, 1> rows;
  rows << Vec3::Constant(w.torso_position), Vec4::Constant(w.torso_orientation),
      Vec3::Constant(w.swing_position), Vec4::Constant(w.swing_orientation);
  return rows;
}

}  // namespace

FootToFootIk::FootToFootIk()
    : problems_{Problem(kinematics::FootToFootChain(Foot::kLeft)),
                Problem(kinematics::FootToFootChain(Foot::kRight))},
      limits_{FootToFootLimits(Foot::kLeft), FootToFootLimits(Foot::kRight)} {}

IkResult FootToFootIk::Solve(Foot support, const Iso3& X_S_torso_target,
                             const Iso3& X_S_swing_target, const LegAngles& q_warm, IkMethod method,
                             const IkOptions& options) {
  detail::RequireValidPose("X_S_torso_target", X_S_torso_target);
  detail::RequireValidPose("X_S_swing_target", X_S_swing_target);
  detail::RequireFiniteVector("q_warm", q_warm);
  const auto s = static_cast<std::size_t>(support);
  Problem& problem = problems_[s];
  problem.SetTarget(kinematics::kTorsoEndEffector, X_S_torso_target);
  problem.SetTarget(kinematics::kSwingSoleEndEffector, X_S_swing_target);
  problem.SetRowWeights(RowWeights(options.weights));
  kinematics::FootToFootVector x = kinematics::ToFootToFootVector(support, q_warm);
  const SolverOutcome outcome = ik::Solve(problem, x, method, options, limits_[s]);
  return {outcome.status, outcome.iterations, outcome.residual,
          kinematics::ToLegAngles(support, x)};
}

}  // namespace naowalk::ik
