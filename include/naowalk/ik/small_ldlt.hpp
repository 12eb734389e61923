#pragma once
// LDL^T solve for the small fixed-size normal equations of Levenberg-Marquardt. At 6 x 6 and
// 11 x 11 a fully unrolled in-place factorisation (no square roots) is about twice as fast as
// Eigen's LLT, whose triangular solves go through its generic kernels; it never allocates.

#include <Eigen/Core>
#include <array>

namespace naowalk::ik::detail {

// Solves A x = b for symmetric positive definite A, reading only A's lower triangle and
// overwriting it with the unit lower factor L below the diagonal and D on it (A = L D L^T).
// b is replaced by x. Returns false (leaving b unusable) if a pivot of D is not positive.
template <int N>
bool LdltSolveInPlace(Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, 1>& b) {
  std::array<double, N> inverse_d;
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {
    if (!(A(k, k) > 0.0)) {
      return false;
    }
    const double inverse = 1.0 / A(k, k);
    inverse_d[static_cast<std::size_t>(k)] = inverse;
    // Right-looking update of the trailing lower triangle, then column k becomes L(:, k).
#pragma GCC unroll 16
    for (int j = k + 1; j < N; ++j) {
      const double l_jk = A(j, k) * inverse;
#pragma GCC unroll 16
      for (int i = j; i < N; ++i) {
        A(i, j) -= A(i, k) * l_jk;
      }
    }
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      A(i, k) *= inverse;
    }
  }
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {  // L y = b
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      b(i) -= A(i, k) * b(k);
    }
  }
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {  // D z = y
    b(k) *= inverse_d[static_cast<std::size_t>(k)];
  }
#pragma GCC unroll 16
  for (int i = N - 1; i >= 0; --i) {  // L^T x = z
    double sum = b(i);
#pragma GCC unroll 16
    for (int k = i + 1; k < N; ++k) {
      sum -= A(k, i) * b(k);
    }
    b(i) = sum;
  }
  return true;
}

}  // namespace naowalk::ik::detail
