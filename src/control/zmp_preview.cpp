#include "naowalk/control/zmp_preview.hpp"

#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::control {

void Validate(const ZmpPreviewOptions& options) {
  const auto positive = [](const char* name, double value) {
    RequireFinite(name, value);
    RequireInput(value > 0.0, name, "> 0", value);
  };
  positive("preview period", options.period_s);
  positive("preview zc", options.zc);
  positive("preview g", options.g);
  positive("preview error weight", options.error_weight);
  positive("preview jerk weight", options.jerk_weight);
  RequireInput(options.preview_samples >= 2, "preview samples", ">= 2", options.preview_samples);
}

ZmpPreview::ZmpPreview(const ZmpPreviewOptions& options) : options_(options) {
  Validate(options_);
  const double dt = options_.period_s;
  a_ << 1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  b_ << dt * dt * dt / 6.0, dt * dt / 2.0, dt;
  c_ << 1.0, 0.0, -options_.zc / options_.g;

  // Augmented system over (e_k, x_k - x_{k-1}) (Katayama): A~ = [1 CA; 0 A], B~ = [CB; B].
  Mat4 at = Mat4::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = c_ * a_;
  at.block<3, 3>(1, 1) = a_;
  Vec4 bt;
  bt(0) = c_.dot(b_);
  bt.tail<3>() = b_;
  Mat4 q = Mat4::Zero();
  q(0, 0) = options_.error_weight;
  const double r = options_.jerk_weight;

  Mat4 p = q;
  for (int i = 0; i < 100000; ++i) {
    const double s = r + bt.dot(p * bt);
    const Mat4 next =
        at.transpose() * p * at - (at.transpose() * p * bt) * (bt.transpose() * p * at) / s + q;
    const double change = (next - p).norm();
    p = next;
    if (change <= 1e-12 * p.norm()) break;
  }
  const double s = r + bt.dot(p * bt);
  const Eigen::RowVector4d k = (bt.transpose() * p * at) / s;
  gi_ = k(0);
  gx_ = k.tail<3>();

  // Preview gains: Gd(1) = -Gi, X(1) = -Ac~' P I~, Gd(j) = B~' X(j-1) / s, X(j) = Ac~' X(j-1).
  const Mat4 ac_t = (at - bt * k).transpose();
  Vec4 xi = -ac_t * p * Vec4::UnitX();
  gd_.assign(static_cast<std::size_t>(options_.preview_samples), 0.0);
  gd_[0] = -gi_;
  for (std::size_t j = 1; j < gd_.size(); ++j) {
    gd_[j] = bt.dot(xi) / s;
    xi = ac_t * xi;
  }
}

double ZmpPreview::Step(CartTableState& state, std::span<const double> reference) const {
  NAOWALK_INVARIANT(reference.size() == gd_.size(), "one reference value per preview sample");
  double u = -gi_ * state.error_sum - gx_.dot(state.x);
  for (std::size_t j = 0; j < gd_.size(); ++j) u -= gd_[j] * reference[j];
  state.x = a_ * state.x + b_ * u;
  state.error_sum += Zmp(state.x) - reference[0];
  return u;
}

}  // namespace naowalk::control
