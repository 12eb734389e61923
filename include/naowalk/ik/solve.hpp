#pragma once
// The one entry point of the three IK methods: Solve(problem, q0, options) -> outcome.

#include "naowalk/common/error.hpp"
#include "naowalk/ik/gradient_descent.hpp"
#include "naowalk/ik/ik_method.hpp"
#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"
#include "naowalk/ik/levenberg_marquardt.hpp"
#include "naowalk/ik/newton_raphson.hpp"

namespace naowalk::ik {

// Solves problem from the initial guess x (overwritten by the result) with `method`.
// limits are applied by Levenberg-Marquardt when options.respect_joint_limits is set; the other
// methods ignore them (paper §3.3). Never allocates, never throws.
template <IkProblem P>
SolverOutcome Solve(P& problem, typename P::Vars& x, IkMethod method, const IkOptions& options,
                    const JointBox<P::kVars>& limits) {
  switch (method) {
    case IkMethod::kNewtonRaphson:
      return SolveNewtonRaphson(problem, x, options.newton_raphson);
    case IkMethod::kLevenbergMarquardt:
      return SolveLevenbergMarquardt(problem, x, options.levenberg_marquardt,
                                     options.respect_joint_limits ? &limits : nullptr);
    case IkMethod::kGradientDescent:
      return SolveGradientDescent(problem, x, options.gradient_descent);
  }
  NAOWALK_INVARIANT(false, "unknown IkMethod");
}

}  // namespace naowalk::ik
