#pragma once
// The stability measurement of paper §4.2-4.3: centre of pressure from the FSRs (Algorithm 4,
// eq. 82), area of support as the convex hull of the sensors on the ground (Algorithm 5), and the
// signed stability margin between them.

#include <array>

#include "naowalk/common/nao_layout.hpp"
#include "naowalk/common/types.hpp"

namespace naowalk::stability {

// How Measure decides which sensors count (paper §4.3).
struct MeasureOptions {
  // A sensor is on the ground when its z in the support-sole frame is below z_eps (m, > 0); the
  // support foot's sensors (z = 0) always are. The paper settles on 1 cm (Fig. 11).
  double z_eps = 0.01;
  // true: sensors not on the ground get zero weight in the CoP (the paper's "filtered" CoP,
  // Fig. 10, used for all its later experiments); false: every reading counts.
  bool filter_off_ground = true;
};

// What the margin means for one measurement.
enum class MarginStatus {
  kNotMeasured,        // no measurement was made (switched off): every other field is empty
  kOk,                 // hull of >= 3 vertices; margin_m is the signed distance to its boundary
  kNoForce,            // the CoP's total force is 0 (robot in the air): cop_S, margin_m are NaN
  kDegenerateSupport,  // force, but fewer than 3 non-collinear sensors on the ground: see margin_m
};

// One stability measurement, in the support-sole frame S.
struct StabilityResult {
  MarginStatus status = MarginStatus::kNotMeasured;
  Vec2 cop_S;            // CoP of eq. 82 projected on the ground plane (x, y), m; NaN for kNoForce
  double total_force_N;  // sum of the forces that entered eq. 82 (only on-ground ones if filtered)
  // Signed stability margin, m: kOk: CoP to the nearest hull edge, + inside, 0 on the edge,
  // - outside (minus the distance to the hull). kDegenerateSupport: the hull is a segment (2
  // vertices) or a point (1), which has no inside, so the margin is minus the CoP's distance to
  // it (<= 0, the limit of a hull flattening onto it); NaN only if no sensor is on the ground
  // (0 vertices, possible only unfiltered). kNoForce: NaN. A NaN is always flagged by status.
  double margin_m;
  std::array<bool, kFsrCount> on_ground;  // per sensor, kFsrNames order: z < z_eps
  int hull_size;                          // number of valid entries of hull_S, 0 to kFsrCount
  // Area of support: hull_S[0, hull_size) counter-clockwise from the lowest-y (then lowest-x)
  // vertex, without collinear vertices, m; the remaining entries are NaN.
  std::array<Vec2, kFsrCount> hull_S;
};

// Measures CoP, area of support and stability margin (Algorithms 4 and 5, eq. 82) from the 8
// sensor positions in S (SensorPositions) and their forces (N, kFsrNames order). Throws InputError
// for z_eps not finite and > 0, a non-finite position, or a force not finite and >= 0. No heap
// allocation; deterministic.
StabilityResult Measure(const std::array<Vec3, kFsrCount>& p_S_sensors, const FsrForces& forces,
                        const MeasureOptions& options);

}  // namespace naowalk::stability
