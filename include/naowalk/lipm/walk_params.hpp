#pragma once
// Parameters of the LIPM walk (paper §2.2, §2.4): step geometry, step timing, heights, y_off.

namespace naowalk::lipm {

// The walk's parameters, SI units. Frames as in paper eq. 1: x forward, y left, z up, origin at
// the ground projection of the torso's position at the start of a step.
//
// Defaults and why:
//  - sx 3.5 cm, sy 5 cm, y_off 16 mm, zc 30 cm, zm 5 cm: the most stable settings of paper §4.4
//    (figures 15-19) on the real NAO.
//  - ts 1.5 s, td 0.75 s (2.25 s per normal step, td/ts = 0.5 as in §4.4): the most robust timing
//    measured in Bullet (ts <= 0.5 s fell there). The paper's 11.25 s per step
//    (ts 7.5 s, td 3.75 s) also walks, only slowly.
//  - steps 8, the length of the measured Bullet runs.
//
// Validate() accepts (ranges chosen to keep the numbers meaningful; every value must be finite):
//  sx    [0, 0.2] m      forward distance from the torso to the support foot at step start
//                        (s_x, eq. 1; the paper walks forward only, so sx >= 0)
//  sy    (0, 0.5] m      sideways distance from the torso to each foot (s_y, eq. 1)
//  ts    [0.05, 300] s   single-support time (t_s, §2.2); the stable evaluation is tested there
//  td    [0, 20] s       double-support time of a normal step (t_d, §2.2), split td/2 + td/2
//  zc    (0, 1] m        constant torso height above the ground (z_c, eq. 11)
//  zm    [0, 0.2] m      peak swing-foot height (z_m, eq. 31)
//  y_off [0, 0.1] m      lateral offset of §2.4: the torso is planned with s'_y = sy + y_off
//  g     [0.1, 100] m/s^2 gravity in the LIPM (eqs. 14-15)
//  steps [2, 1000]       number of steps, including the special first and last steps of §2.4
struct WalkParams {
  double sx = 0.035;     // m, s_x
  double sy = 0.05;      // m, s_y
  double ts = 1.5;       // s, single-support time t_s
  double td = 0.75;      // s, double-support time t_d of a normal step
  double zc = 0.30;      // m, torso height z_c
  double zm = 0.05;      // m, swing-foot peak height z_m
  double y_off = 0.016;  // m, y_off of §2.4
  double g = 9.81;       // m/s^2
  int steps = 8;         // steps in the walk (>= 2: the first and the last step)
};

// Throws naowalk::InputError naming the first bad parameter, its value and the allowed range,
// e.g. "ts must be in [0.05, 300] s, got -1" or "zc must be finite, got nan".
void Validate(const WalkParams& params);

}  // namespace naowalk::lipm
