#pragma once
// A force-sensitive resistor's transfer from the force on its pad to its calibrated reading,
// beyond noise and saturation (fsr_model.hpp): off by default (the reading is the force).
//  - Nonlinearity n: the reading bows above the straight line through 0 and full scale, by at
//    most n x full scale at half scale: r = F + 4 n F (S - F) / S for F in [0, S], r = F beyond
//    (S = kFsrFullScale). A resistive sensor's sensitivity falls as the load grows, which a
//    straight-line calibration leaves as this bow.
//  - Hysteresis h: the reading lags the force through a play of width h x F around it, so the
//    unloading reading is up to h x F above the loading one at the same force.

#include "naowalk/common/nao_layout.hpp"

namespace naowalk::sim {

// N: the NAO's FSRs read 0-25 N each (Aldebaran's FSR documentation).
constexpr double kFsrFullScale = 25.0;

struct FsrTransferOptions {
  double nonlinearity = 0.0;  // fraction of full scale, [0, 0.25]
  double hysteresis = 0.0;    // fraction of the force, [0, 0.5]
};

// Throws InputError naming the figure when it is out of range.
void Validate(const FsrTransferOptions& options);

// The nonlinear part alone: r(F) above, for F >= 0.
double FsrNonlinearReading(double force, double nonlinearity);

class FsrTransfer {
 public:
  explicit FsrTransfer(const FsrTransferOptions& options);
  // The 8 readings for the 8 pad forces (N, >= 0); the play remembers the last readings.
  FsrForces Read(const FsrForces& force);

 private:
  FsrTransferOptions options_;
  FsrForces last_ = FsrForces::Zero();
};

}  // namespace naowalk::sim
