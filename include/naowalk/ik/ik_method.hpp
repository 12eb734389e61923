#pragma once
// Names of the three inverse-kinematics methods of paper §3.3 and of a solve's outcome.

#include <string_view>

namespace naowalk::ik {

// Newton-Raphson (Algorithm 1), Levenberg-Marquardt (Algorithm 2), gradient descent with
// momentum (Algorithm 3).
enum class IkMethod { kNewtonRaphson, kLevenbergMarquardt, kGradientDescent };

// How a solve ended:
//  kConverged     |p(q) - p_d| < tolerance;
//  kMaxIterations the iteration limit was reached first;
//  kLocalMinimum  the (projected) gradient (LM) or the step (GD) became negligible first, or
//                 LM could not lower the error even at its largest damping;
//  kSingular      Newton-Raphson met a Jacobian whose smallest singular value is negligible
//                 against its largest (the pseudo-inverse step would be unbounded).
enum class IkStatus { kConverged, kMaxIterations, kLocalMinimum, kSingular };

// "converged", "max-iterations", "local-minimum", "singular".
const char* ToString(IkStatus status);

// "nr", "lm", "gd".
const char* ToString(IkMethod method);

// Parses "nr", "lm" or "gd"; throws InputError for anything else.
IkMethod ParseIkMethod(std::string_view name);

}  // namespace naowalk::ik
