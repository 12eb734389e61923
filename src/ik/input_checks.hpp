#pragma once
// Caller-input checks shared by the IK front ends (private to the ik module).

#include <string_view>

#include "naowalk/common/error.hpp"
#include "naowalk/common/types.hpp"

namespace naowalk::ik::detail {

// Throws InputError unless X is finite and its linear part a rotation (to 1e-9).
inline void RequireValidPose(std::string_view name, const Iso3& X) {
  if (!X.matrix().topRows<3>().allFinite()) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        RequireFinite(name, X.matrix()(i, j));
      }
    }
  }
  const Mat3& R = X.linear();
  const double orthogonality = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  RequireInput(orthogonality < 1e-9, name, "a rigid transform (orthonormal rotation)",
               orthogonality);
  RequireInput(R.determinant() > 0.0, name, "a proper rotation (determinant +1)", R.determinant());
}

// Throws InputError unless every entry of q is finite.
template <typename Derived>
void RequireFiniteVector(std::string_view name, const Eigen::MatrixBase<Derived>& q) {
  if (!q.allFinite()) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      RequireFinite(name, q(i));
    }
  }
}

}  // namespace naowalk::ik::detail
