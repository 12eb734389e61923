#include "naowalk/sim/compliant_sole.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

namespace {

constexpr int kPadSamples = 5;       // per side of a pad
constexpr int kMaxIterations = 60;   // Newton steps (a solve takes about 5)
constexpr double kTolerance = 1e-7;  // on the force and moment balance, relative to F
constexpr double kRimInset = 0.002;  // m, the CoP's least distance to the rim

Eigen::Vector3d Row(const Vec2& p) { return {1.0, p.x(), p.y()}; }

}  // namespace

void Validate(const SoleOptions& o) {
  RequireFinite("sole pad_size", o.pad_size);
  RequireInput(o.pad_size > 0.0 && o.pad_size <= 0.03, "sole pad_size", "in (0, 0.03] m",
               o.pad_size);
  RequireFinite("sole pad_share", o.pad_share);
  RequireInput(o.pad_share > 0.0 && o.pad_share < 1.0, "sole pad_share", "in (0, 1)", o.pad_share);
  RequireFinite("sole cell", o.cell);
  RequireInput(o.cell > 0.0 && o.cell <= 0.01, "sole cell", "in (0, 0.01] m", o.cell);
}

CompliantSole::CompliantSole(Foot foot, const SoleOptions& options, const SoleOutline& outline)
    : foot_(foot), options_(options), outline_(outline) {
  Validate(options_);
  for (int k = 0; k < kFsrPerFoot; ++k) {
    const auto& p = kFsrPositionsInSole[static_cast<std::size_t>(FsrOffset(foot) + k)];
    pads_[static_cast<std::size_t>(k)] = Vec2(p[0], p[1]);
  }
  const double half = 0.5 * options_.pad_size;
  const double sole_area =
      (outline_.front + outline_.back) * (outline_.YMax(foot_) - outline_.YMin(foot_));
  const double pads_area = kFsrPerFoot * options_.pad_size * options_.pad_size;
  // Uniform sinking: pads_area k_pad / (pads_area k_pad + layer_area k_layer) = pad_share.
  k_layer_ = 1.0;
  k_pad_ = options_.pad_share / (1.0 - options_.pad_share) * (sole_area - pads_area) / pads_area;
  // The layer: cells tiling the outline exactly, each less its overlap with the pads.
  const double length = outline_.front + outline_.back;
  const double width = outline_.YMax(foot_) - outline_.YMin(foot_);
  const int nx = static_cast<int>(std::ceil(length / options_.cell - 1e-9));
  const int ny = static_cast<int>(std::ceil(width / options_.cell - 1e-9));
  const double hx = length / nx, hy = width / ny;
  const auto overlap = [](double lo, double hi, double centre, double half_side) {
    return std::max(0.0, std::min(hi, centre + half_side) - std::max(lo, centre - half_side));
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x0 = -outline_.back + i * hx, y0 = outline_.YMin(foot_) + j * hy;
      double area = hx * hy;
      for (const Vec2& pad : pads_) {
        area -= overlap(x0, x0 + hx, pad.x(), half) * overlap(y0, y0 + hy, pad.y(), half);
      }
      if (area > 1e-12 * hx * hy) {
        cells_.push_back({Vec2(x0 + 0.5 * hx, y0 + 0.5 * hy), k_layer_ * area, -1});
      }
    }
  }
  const double s = options_.pad_size / kPadSamples;
  for (int k = 0; k < kFsrPerFoot; ++k) {
    for (int i = 0; i < kPadSamples; ++i) {
      for (int j = 0; j < kPadSamples; ++j) {
        const Vec2 p =
            pads_[static_cast<std::size_t>(k)] + Vec2(-half + (i + 0.5) * s, -half + (j + 0.5) * s);
        cells_.push_back({p, k_pad_ * s * s, k});
      }
    }
  }
}

double CompliantSole::StiffnessAt(const Vec2& p_S) const {
  for (const Vec2& pad : pads_) {
    if ((p_S - pad).cwiseAbs().maxCoeff() < 0.5 * options_.pad_size) return k_pad_;
  }
  return k_layer_;
}

void CompliantSole::Solve(double force, const Vec2& p_S_cop) {
  // A layer of finite thickness cannot take a line load on the very rim: the CoP is kept
  // kRimInset inside it.
  const Vec2 cop(
      std::clamp(p_S_cop.x(), -outline_.back + kRimInset, outline_.front - kRimInset),
      std::clamp(p_S_cop.y(), outline_.YMin(foot_) + kRimInset, outline_.YMax(foot_) - kRimInset));
  const Eigen::Vector3d target = force * Row(cop);
  // The plane minimises the convex energy E(q) = sum k A max(0, d)^2 / 2 - q . target, whose
  // gradient is the layer's force and moments minus the target's: Newton steps, halved while they
  // do not lower E. One pass over the cells gives E, its gradient and its Hessian.
  struct Pass {
    double energy = 0.0;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  };
  const auto evaluate = [this, &target](const Eigen::Vector3d& q) {
    Pass pass;
    double s0 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;  // the active cells' k A moments
    for (const Cell& cell : cells_) {
      const double x = cell.p.x(), y = cell.p.y();
      const double d = q[0] + q[1] * x + q[2] * y;
      if (d <= 0.0) continue;
      const double kd = cell.k_area * d;
      pass.energy += 0.5 * kd * d;
      pass.gradient += kd * Eigen::Vector3d(1.0, x, y);
      s0 += cell.k_area;
      sx += cell.k_area * x;
      sy += cell.k_area * y;
      sxx += cell.k_area * x * x;
      sxy += cell.k_area * x * y;
      syy += cell.k_area * y * y;
    }
    pass.energy -= q.dot(target);
    pass.gradient -= target;
    pass.hessian << s0, sx, sy, sx, sxx, sxy, sy, sxy, syy;
    return pass;
  };
  // From the last solve scaled to this force (the field is linear in F), else a flat sinking.
  Eigen::Vector3d q;
  if (last_force_ > 0.0) {
    q = plane_ * (force / last_force_);
  } else {
    double k_total = 0.0;
    for (const Cell& cell : cells_) k_total += cell.k_area;
    q = Eigen::Vector3d(force / k_total, 0.0, 0.0);
  }
  Pass pass = evaluate(q);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    if (pass.gradient.norm() <= kTolerance * force) break;
    Eigen::Matrix3d hessian = pass.hessian;
    hessian.diagonal().array() += 1e-12 * hessian.trace();
    const Eigen::Vector3d step = -hessian.ldlt().solve(pass.gradient);
    double t = 1.0;
    Pass trial = evaluate(q + step);
    while (t > 1e-6 && trial.energy > pass.energy + 1e-4 * t * pass.gradient.dot(step)) {
      t *= 0.5;
      trial = evaluate(q + t * step);
    }
    if (t <= 1e-6) break;  // no descent left within rounding: converged
    q += t * step;
    pass = trial;
  }
  plane_ = q;
  last_force_ = force;
}

std::array<double, kFsrPerFoot> CompliantSole::PadForces(double force, const Vec2& p_S_cop) {
  std::array<double, kFsrPerFoot> pads{0.0, 0.0, 0.0, 0.0};
  RequireFinite("sole force", force);
  RequireInput(force >= 0.0, "sole force", ">= 0 N", force);
  if (force == 0.0) {
    plane_.setZero();
    last_force_ = 0.0;
    return pads;
  }
  Solve(force, p_S_cop);
  for (const Cell& cell : cells_) {
    if (cell.pad >= 0) {
      pads[static_cast<std::size_t>(cell.pad)] +=
          cell.k_area * std::max(0.0, plane_.dot(Row(cell.p)));
    }
  }
  return pads;
}

double CompliantSole::Pressure(const Vec2& p_S) const {
  if (p_S.x() < -outline_.back || p_S.x() > outline_.front || p_S.y() < outline_.YMin(foot_) ||
      p_S.y() > outline_.YMax(foot_)) {
    return 0.0;
  }
  return StiffnessAt(p_S) * std::max(0.0, plane_.dot(Row(p_S)));
}

double CompliantSole::LayerForce() const {
  double f = 0.0;
  for (const Cell& cell : cells_) f += cell.k_area * std::max(0.0, plane_.dot(Row(cell.p)));
  return f;
}

Vec2 CompliantSole::LayerCop() const {
  Vec2 m = Vec2::Zero();
  for (const Cell& cell : cells_)
    m += cell.k_area * std::max(0.0, plane_.dot(Row(cell.p))) * cell.p;
  const double f = LayerForce();
  return f > 0.0 ? Vec2(m / f) : Vec2::Zero();
}

}  // namespace naowalk::sim
