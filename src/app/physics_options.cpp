#include "physics_options.hpp"

#include "data_file.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/sim/robot_profile.hpp"

namespace naowalk::app {

void AddPhysicsOptions(CLI::App& cmd, sim::SimOptions& options, PhysicsFlags& flags) {
  cmd.add_option("--robot", flags.robot,
                 "Robot profile: nao (the NAO's sensor figures from --robot-file) or ideal (every "
                 "sensor exact and current)")
      ->capture_default_str();
  cmd.add_option("--robot-file", flags.robot_file,
                 std::string("The nao profile's TOML file (default ") + sim::kNaoRobotFile + ")")
      ->type_name("FILE.toml");
  cmd.add_option("--dt", options.dt, "Physics time step [s]")->capture_default_str();
  cmd.add_option("--solver", flags.solver,
                 "Contact solver: naowalk (fast, mimic and limit rows after the contacts) or "
                 "bullet (Bullet's btMultiBodyConstraintSolver)")
      ->capture_default_str();
  cmd.add_option("--solver-iterations", options.solver_iterations,
                 "Constraint solver iterations per physics step")
      ->capture_default_str();
  cmd.add_option("--friction", options.friction, "Coulomb friction between the feet and the ground")
      ->capture_default_str();
  cmd.add_option("--self-collision", flags.self_collision,
                 "on: one leg collides with the other; off: they pass through each other")
      ->capture_default_str();
}

void ResolvePhysicsOptions(const PhysicsFlags& flags, sim::SimOptions& options) {
  // The nao profile's own file is found as naowalk's data (data_file.hpp).
  const bool own_file = flags.robot == "nao" && flags.robot_file.empty();
  sim::ApplyRobotProfile(flags.robot, own_file ? DataFile(sim::kNaoRobotFile) : flags.robot_file,
                         options);
  RequireFinite("--dt", options.dt);
  RequireInput(options.dt >= 1e-4 && options.dt <= 5e-3, "--dt", "in [0.0001, 0.005] s",
               options.dt);
  RequireInput(options.solver_iterations >= 1 && options.solver_iterations <= 1000,
               "--solver-iterations", "in [1, 1000]", options.solver_iterations);
  RequireFinite("--friction", options.friction);
  RequireInput(options.friction >= 0.0 && options.friction <= 5.0, "--friction", "in [0, 5]",
               options.friction);
  options.self_collision = ChooseBetween("--self-collision", flags.self_collision, "on", "off");
  const bool naowalk = ChooseBetween("--solver", flags.solver, "naowalk", "bullet");
  options.reference_solver = !naowalk;
  options.hard_joint_rows_last = naowalk;
  options.joint_row_passes = naowalk ? 1 : 2;
}

}  // namespace naowalk::app
