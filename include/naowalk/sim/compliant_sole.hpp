#pragma once
// The foot's sole as a compliant layer under a rigid foot, and the 4 FSR pads in it: how the
// ground's push on one foot spreads over the sole and how much of it each pad feels.
//
// Bullet's foot is rigid: its contact gives the foot's normal force F and centre of pressure c,
// not how the force is spread. A rigid plate pressed into an elastic (Winkler) layer settles by a
// plane, sinking d(x, y) = w + a x + b y, and the layer pushes back p = k(x, y) max(0, d): where
// the plane lifts off, the layer carries nothing. Given F and c, that p is unique (the plate's
// force and moment balance). The layer is stiff under the 4 pads (squares at the FSR positions)
// and soft elsewhere over the sole outline, as the NAO's load path runs through its FSRs; each pad
// reads the pressure integrated over its area. So the pads carry nearly all the load while c is
// well inside them, and less as c moves towards the rim: load on the toe or the heel rim,
// beyond the pads, is felt by no sensor.

#include <array>
#include <vector>

#include "naowalk/common/nao_layout.hpp"

namespace naowalk::sim {

struct SoleOptions {
  // Side of each square pad, m. [est] The FSR's active area is not published; 10 mm is a typical
  // force-sensing-resistor disc.
  double pad_size = 0.010;
  // Share of a centred, flat load that the pads carry (0, 1): sets the pads' stiffness against
  // the rest of the layer. [est] Teams treat the standing sum of the 8 FSRs as the robot's weight
  // (rUNSWift assumes about 5 kg for the 5.3 kg NAO), so the pads carry nearly all of it.
  double pad_share = 0.94;
  // Side of the cells (at most) the layer is integrated over, m; the pads are sampled 5 x 5.
  double cell = 0.004;
};

// Throws InputError naming the option for a pad not in (0, 0.03] m, a share not in (0, 1) or a
// cell not in (0, 0.01] m.
void Validate(const SoleOptions& options);

class CompliantSole {
 public:
  CompliantSole(Foot foot, const SoleOptions& options, const SoleOutline& outline = {});

  // Solves the layer for normal force F (N, >= 0) at CoP p_S_cop (sole frame, m; within the
  // outline) and returns the pads' forces (FL, FR, RL, RR of the foot), N. Zero for F = 0.
  std::array<double, kFsrPerFoot> PadForces(double force, const Vec2& p_S_cop);

  // The pressure of the last solve at p_S (sole frame), N/m^2; 0 off the outline.
  double Pressure(const Vec2& p_S) const;
  // The last solve's force and CoP over the whole layer (they match its inputs), N and m.
  double LayerForce() const;
  Vec2 LayerCop() const;

 private:
  struct Cell {
    Vec2 p;         // centre, sole frame, m
    double k_area;  // stiffness x area: N/m per m of sinking
    int pad;        // 0-3 for a pad sample, -1 for the rest of the layer
  };
  double StiffnessAt(const Vec2& p_S) const;
  void Solve(double force, const Vec2& p_S_cop);

  Foot foot_;
  SoleOptions options_;
  SoleOutline outline_;
  std::array<Vec2, kFsrPerFoot> pads_;
  double k_pad_ = 0.0, k_layer_ = 0.0;  // N/m^3 (pressure per m of sinking)
  std::vector<Cell> cells_;
  Eigen::Vector3d plane_ = Eigen::Vector3d::Zero();  // (w, a, b) of the last solve
  double last_force_ = 0.0;                          // N, its force (0: none yet)
};

}  // namespace naowalk::sim
