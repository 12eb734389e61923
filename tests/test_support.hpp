#pragma once
// Helpers shared by the tests: seeded generators and matrix comparisons with tolerances.

#include <Eigen/Core>
#include <random>
#include <sstream>
#include <string>

namespace naowalk::testing {

// A local generator with a fixed seed; tests never use a global rand().
inline std::mt19937_64 SeededRng(std::uint64_t seed = 20261213) { return std::mt19937_64(seed); }

// Uniform double in [lo, hi].
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Largest absolute entry of a - b.
template <typename A, typename B>
double MaxAbsDiff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Printable matrix for failure messages.
template <typename A>
std::string Str(const Eigen::MatrixBase<A>& a) {
  std::ostringstream out;
  out << a;
  return out.str();
}

}  // namespace naowalk::testing
