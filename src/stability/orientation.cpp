#include "naowalk/stability/orientation.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace naowalk::stability {

namespace {

// Unit roundoff of double: half the distance from 1 to the next double.
constexpr double kRoundoff = std::numeric_limits<double>::epsilon() / 2;

// Knuth's error-free sum: sum + error == a + b exactly.
struct TwoTerm {
  double value;
  double error;
};

TwoTerm TwoSum(double a, double b) {
  const double sum = a + b;
  const double b_virtual = sum - a;
  const double a_virtual = sum - b_virtual;
  return {sum, (a - a_virtual) + (b - b_virtual)};
}

// Error-free product through one fused multiply-add: product + error == a * b exactly.
TwoTerm TwoProduct(double a, double b) {
  const double product = a * b;
  return {product, std::fma(a, b, -product)};
}

// Exact sign of a*b - c*d + e*f - g*h + i*j - k*l: the six products are split error-free into
// twelve doubles, which are summed into a nonoverlapping expansion (components of increasing
// magnitude, zeros dropped). The last component dominates the sum of the others, so its sign is
// the sign of the exact total.
int ExactOrientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  // (b - a) x (c - a) = ax*by - ay*bx + bx*cy - by*cx + cx*ay - cy*ax.
  const std::array<TwoTerm, 6> products = {TwoProduct(a.x(), b.y()), TwoProduct(-a.y(), b.x()),
                                           TwoProduct(b.x(), c.y()), TwoProduct(-b.y(), c.x()),
                                           TwoProduct(c.x(), a.y()), TwoProduct(-c.y(), a.x())};
  std::array<double, 12> expansion{};
  int length = 0;
  const auto grow = [&expansion, &length](double term) {
    double carry = term;
    int kept = 0;
    for (int i = 0; i < length; ++i) {
      const TwoTerm sum = TwoSum(carry, expansion[i]);
      carry = sum.value;
      if (sum.error != 0.0) expansion[kept++] = sum.error;
    }
    if (carry != 0.0) expansion[kept++] = carry;
    length = kept;
  };
  for (const TwoTerm& product : products) {
    grow(product.error);
    grow(product.value);
  }
  if (length == 0) return 0;
  return expansion[length - 1] > 0.0 ? 1 : -1;
}

}  // namespace

int Orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (b.x() - a.x()) * (c.y() - a.y());
  const double right = (b.y() - a.y()) * (c.x() - a.x());
  const double determinant = left - right;
  // Three roundings in each product (two differences, one multiplication) and one in the final
  // difference move the computed determinant by at most (4u + O(u^2)) (|left| + |right|) from the
  // exact one; 8u leaves ample slack for the rounding of the bound itself.
  const double error_bound = 8.0 * kRoundoff * (std::abs(left) + std::abs(right));
  if (determinant > error_bound) return 1;
  if (determinant < -error_bound) return -1;
  return ExactOrientation(a, b, c);
}

}  // namespace naowalk::stability
