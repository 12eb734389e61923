#include "naowalk/sim/fsr_transfer.hpp"

#include <algorithm>

#include "naowalk/common/error.hpp"

namespace naowalk::sim {

void Validate(const FsrTransferOptions& o) {
  RequireFinite("fsr nonlinearity", o.nonlinearity);
  RequireInput(o.nonlinearity >= 0.0 && o.nonlinearity <= 0.25, "fsr nonlinearity", "in [0, 0.25]",
               o.nonlinearity);
  RequireFinite("fsr hysteresis", o.hysteresis);
  RequireInput(o.hysteresis >= 0.0 && o.hysteresis <= 0.5, "fsr hysteresis", "in [0, 0.5]",
               o.hysteresis);
}

double FsrNonlinearReading(double force, double nonlinearity) {
  if (force >= kFsrFullScale) return force;
  return force + 4.0 * nonlinearity * force * (kFsrFullScale - force) / kFsrFullScale;
}

FsrTransfer::FsrTransfer(const FsrTransferOptions& options) : options_(options) {
  Validate(options_);
}

FsrForces FsrTransfer::Read(const FsrForces& force) {
  FsrForces out;
  for (int i = 0; i < kFsrCount; ++i) {
    const double r = FsrNonlinearReading(std::max(0.0, force[i]), options_.nonlinearity);
    // The play: the reading stays where it was while within h r / 2 of the force's reading.
    const double half = 0.5 * options_.hysteresis * r;
    out[i] = std::clamp(last_[i], r - half, r + half);
  }
  last_ = out;
  return out;
}

}  // namespace naowalk::sim
