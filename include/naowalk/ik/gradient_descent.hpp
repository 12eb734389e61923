#pragma once
// Gradient descent with momentum (paper Algorithm 3): constant step size alpha on
// E(q) = |p(q) - p_d|^2, smoothed by dq_k = (1 - gamma) dq_n + gamma dq_(k-1). Allocation-free.

#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"

namespace naowalk::ik {

// Runs Algorithm 3 from x; x ends at the last iterate.
template <IkProblem P>
SolverOutcome SolveGradientDescent(P& problem, typename P::Vars& x,
                                   const GradientDescentOptions& options) {
  typename P::Residual e;
  typename P::Jacobian J;
  typename P::Vars step = P::Vars::Zero();
  double norm = problem.Evaluate(x, e);
  for (int k = 0;; ++k) {
    if (norm < options.tolerance) {
      return {IkStatus::kConverged, k, norm};
    }
    if (k >= options.max_iterations) {
      return {IkStatus::kMaxIterations, k, norm};
    }
    problem.ComputeJacobian(J);
    const typename P::Vars descent = -2.0 * options.alpha * J.transpose().lazyProduct(e);
    if (k == 0) {
      step = descent;
    } else {
      step = (1.0 - options.gamma) * descent + options.gamma * step;
    }
    if (step.norm() < options.step_tolerance) {
      return {IkStatus::kLocalMinimum, k, norm};
    }
    x += step;
    norm = problem.Evaluate(x, e);
  }
}

}  // namespace naowalk::ik
