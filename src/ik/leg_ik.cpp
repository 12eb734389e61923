#include "naowalk/ik/leg_ik.hpp"

#include "input_checks.hpp"
#include "naowalk/ik/solve.hpp"

namespace naowalk::ik {
namespace {

JointBox<kJointsPerLeg> LegLimits(Foot foot) {
  const kinematics::JointLimits& limits = kinematics::LegJointLimits();
  return {limits.lower.segment<kJointsPerLeg>(LegOffset(foot)),
          limits.upper.segment<kJointsPerLeg>(LegOffset(foot))};
}

}  // namespace

LegIk::LegIk()
    : problems_{Problem(kinematics::LegChain(Foot::kLeft)),
                Problem(kinematics::LegChain(Foot::kRight))},
      limits_{LegLimits(Foot::kLeft), LegLimits(Foot::kRight)} {}

LegIkResult LegIk::Solve(Foot foot, const Iso3& X_torso_sole_target,
                         const kinematics::LegVector& q_warm, IkMethod method,
                         const IkOptions& options) {
  detail::RequireValidPose("X_torso_sole_target", X_torso_sole_target);
  detail::RequireFiniteVector("q_warm", q_warm);
  const auto f = static_cast<std::size_t>(foot);
  Problem& problem = problems_[f];
  problem.SetTarget(0, X_torso_sole_target);
  kinematics::LegVector x = q_warm;
  const SolverOutcome outcome = ik::Solve(problem, x, method, options, limits_[f]);
  return {outcome.status, outcome.iterations, outcome.residual, x};
}

}  // namespace naowalk::ik
