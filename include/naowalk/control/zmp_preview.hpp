#pragma once
// ZMP preview control on the cart-table model (Kajita et al. 2003, "Biped walking pattern
// generation by using preview control of zero-moment point", ICRA; in Katayama's form with an
// integral of the ZMP error): one horizontal axis of the centre of mass c, driven by its jerk, so
// that the table's ZMP p = c - (zc / g) c'' follows a reference known `preview_samples` ahead.
// The gains come from the discrete Riccati equation, solved once; a step does not allocate.

#include <span>
#include <vector>

#include "naowalk/common/types.hpp"

namespace naowalk::control {

struct ZmpPreviewOptions {
  double period_s = 0.01;     // s, sample period of the controller
  double zc = 0.30;           // m, height of the cart (the LIPM's mass) above the ground
  double g = 9.81;            // m/s^2
  int preview_samples = 100;  // samples of the reference seen ahead (1 s at 100 Hz)
  double error_weight = 1.0;  // Qe: weight of the ZMP error
  double jerk_weight = 1e-6;  // R: weight of the jerk (Kajita: R / Qe = 1e-6)
};

// Throws InputError naming the option for a period, height, gravity or weight <= 0, or fewer
// than 2 preview samples.
void Validate(const ZmpPreviewOptions& options);

// One axis's state: c (m), c' (m/s), c'' (m/s^2), and the summed ZMP error (m) of the integral
// action.
struct CartTableState {
  Vec3 x = Vec3::Zero();
  double error_sum = 0.0;
};

class ZmpPreview {
 public:
  // Solves the Riccati equation of the augmented (error, state-increment) system by iteration.
  explicit ZmpPreview(const ZmpPreviewOptions& options);

  const ZmpPreviewOptions& Options() const { return options_; }
  // The table's ZMP of a state: c - (zc / g) c'', m.
  double Zmp(const Vec3& x) const { return c_.dot(x); }
  // Advances one period: jerk u = -Gi sum(e) - Gx x - sum_j Gd(j) p_ref(k + j), with
  // reference[j - 1] = p_ref(k + j), j = 1 .. preview_samples (reference.size() must be
  // preview_samples), then x <- A x + B u and the error of the new ZMP is added to the sum
  // against reference[0]. Returns the jerk, m/s^3.
  double Step(CartTableState& state, std::span<const double> reference) const;

  // The gains, for tests.
  double IntegralGain() const { return gi_; }
  const Eigen::RowVector3d& StateGain() const { return gx_; }
  const std::vector<double>& PreviewGains() const { return gd_; }

 private:
  ZmpPreviewOptions options_;
  Mat3 a_;
  Vec3 b_;
  Eigen::RowVector3d c_;
  double gi_ = 0.0;
  Eigen::RowVector3d gx_;
  std::vector<double> gd_;
};

}  // namespace naowalk::control
