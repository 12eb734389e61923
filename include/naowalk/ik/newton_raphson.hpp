#pragma once
// Newton-Raphson (paper Algorithm 1): q_(k+1) = q_k + J^+ (p_d - p(q_k)), J^+ applied through a
// complete orthogonal decomposition of the fixed-size Jacobian (column-pivoted QR, then an
// orthogonal reduction of R: the minimum-norm least-squares solution, which for the
// overdetermined foot-to-foot system is the Gauss-Newton step). Allocation-free.

#include <Eigen/QR>

#include "naowalk/ik/ik_options.hpp"
#include "naowalk/ik/ik_problem.hpp"

namespace naowalk::ik {

// Runs Algorithm 1 from x (the initial guess); x ends at the last iterate, which is finite in
// every outcome: a near-singular Jacobian (numerical rank below kVars at
// options.singular_tolerance, the decomposition's pivot ratio) stops the solve with kSingular
// before its step is taken.
template <IkProblem P>
SolverOutcome SolveNewtonRaphson(P& problem, typename P::Vars& x,
                                 const NewtonRaphsonOptions& options) {
  typename P::Residual e;
  typename P::Jacobian J;
  Eigen::CompleteOrthogonalDecomposition<typename P::Jacobian> cod;
  cod.setThreshold(options.singular_tolerance);
  double norm = problem.Evaluate(x, e);
  for (int k = 0;; ++k) {
    if (norm < options.tolerance) {
      return {IkStatus::kConverged, k, norm};
    }
    if (k >= options.max_iterations) {
      return {IkStatus::kMaxIterations, k, norm};
    }
    problem.ComputeJacobian(J);
    cod.compute(J);
    if (cod.rank() < P::kVars) {
      return {IkStatus::kSingular, k, norm};
    }
    x -= cod.solve(e);  // delta q = J^+ (p_d - p(q_k))
    norm = problem.Evaluate(x, e);
  }
}

}  // namespace naowalk::ik
