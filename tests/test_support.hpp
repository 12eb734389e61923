#pragma once
// Helpers shared by the tests: seeded generators, matrix comparisons with tolerances, and the
// process's peak memory.

#include <Eigen/Core>
#include <fstream>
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

// This process's peak resident memory so far (VmHWM), kB; 0 where /proc does not say.
inline long PeakResidentKb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return 0;
}

}  // namespace naowalk::testing
