#include "walk_params_options.hpp"

namespace naowalk::app {

void AddWalkParamsOptions(CLI::App& cmd, lipm::WalkParams& p) {
  cmd.add_option("--sx", p.sx, "Support foot ahead of the torso at step start, s_x [m]")
      ->capture_default_str();
  cmd.add_option("--sy", p.sy, "Each foot beside the torso, s_y [m]")->capture_default_str();
  cmd.add_option("--ts", p.ts, "Single-support time, t_s [s]")->capture_default_str();
  cmd.add_option("--td", p.td, "Double-support time of a normal step, t_d [s]")
      ->capture_default_str();
  cmd.add_option("--zc", p.zc, "Torso height above the ground, z_c [m]")->capture_default_str();
  cmd.add_option("--zm", p.zm, "Peak swing-foot height, z_m [m]")->capture_default_str();
  cmd.add_option("--y-off", p.y_off, "Torso planned with s_y + y_off, y_off [m]")
      ->capture_default_str();
  cmd.add_option("--g", p.g, "Gravity in the LIPM [m/s^2]")->capture_default_str();
  cmd.add_option("--steps", p.steps, "Steps, including the first and the last one")
      ->capture_default_str();
}

}  // namespace naowalk::app
