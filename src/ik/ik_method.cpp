#include "naowalk/ik/ik_method.hpp"

#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::ik {

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kMaxIterations:
      return "max-iterations";
    case IkStatus::kLocalMinimum:
      return "local-minimum";
    case IkStatus::kSingular:
      return "singular";
  }
  NAOWALK_INVARIANT(false, "unknown IkStatus");
}

const char* ToString(IkMethod method) {
  switch (method) {
    case IkMethod::kNewtonRaphson:
      return "nr";
    case IkMethod::kLevenbergMarquardt:
      return "lm";
    case IkMethod::kGradientDescent:
      return "gd";
  }
  NAOWALK_INVARIANT(false, "unknown IkMethod");
}

IkMethod ParseIkMethod(std::string_view name) {
  if (name == "nr") {
    return IkMethod::kNewtonRaphson;
  }
  if (name == "lm") {
    return IkMethod::kLevenbergMarquardt;
  }
  if (name == "gd") {
    return IkMethod::kGradientDescent;
  }
  throw InputError("ik method must be one of nr, lm, gd, got " + std::string(name));
}

}  // namespace naowalk::ik
