#pragma once
// One NAO joint's drive between the joint controller's setpoint and the link, as the robot
// profile describes it (all off by default: the ideal servo):
//  - the joint board takes the setpoint after a command latency once per board period (when it
//    also reads the encoders);
//  - the motor side follows that reference with the identified response of the real joint, a
//    second-order lag T^2 y'' + 2 D T y' + y = u whose speed is limited;
//  - a spring and damper (the drivetrain and the board's position loop: full torque at a given
//    error) carries the link after it, through a backlash dead band;
//  - the motor limits the torque: its current limit scales with stiffness, and its torque-speed
//    line through the gearbox (ratio, efficiency) lowers it as the joint speeds up;
//  - the motor's own Coulomb and viscous friction, seen at the joint through the gearbox.
// The simulation applies the result with BulletWorld::SetJointMotor, and the friction with
// WorldOptions::joint_friction. One motor can drive two joints through a compliant coupling
// (the NAO's HipYawPitch pair): Drive gives each further joint its own spring to the motor side.

#include <vector>

namespace naowalk::sim {

struct ActuatorOptions {
  double board_period_s = 0.0;           // s between the board's updates; 0: every physics step
  double command_latency_s = 0.0;        // s from the setpoint to the board, >= 0
  double response_time_s = 0.0;          // T of the second-order lag, s; 0: the motor side is the
                                         // reference itself
  double response_damping = 1.0;         // D of the lag, > 0
  double response_speed = 0.0;           // rad/s, the motor side's speed limit; 0: none
  double backlash_rad = 0.0;             // width of the dead band, rad
  double full_torque_error_rad = 0.005;  // spring: the full effort at this deflection, rad (> 0)
  double damping_time_s = 0.01;          // damper = spring x this, s
  double gear_ratio = 0.0;               // motor turns per joint turn; 0: no torque-speed line
  double motor_no_load_speed = 0.0;      // rad/s at the motor
  double motor_stall_torque = 0.0;       // N m at the motor
  double gear_efficiency = 1.0;          // (0, 1]
  double motor_coulomb_friction = 0.0;   // N m at the motor, >= 0
  double motor_viscous_friction = 0.0;   // N m s/rad at the motor, >= 0
};

// Throws InputError naming the option for a figure out of range.
void Validate(const ActuatorOptions& options);

// What the joint motor gets for one physics step.
struct MotorCommand {
  double position = 0.0;    // rad, the spring's rest angle
  double velocity = 0.0;    // rad/s, the damper's reference rate
  double stiffness = 0.0;   // N m/rad
  double damping = 0.0;     // N m s/rad
  double max_torque = 0.0;  // N m
};

// The motor's torque bound at joint speed omega (rad/s): stiffness x effort (the current limit),
// and no more than the torque-speed line through the gearbox allows, efficiency x ratio x stall
// x (1 - ratio |omega| / no-load speed), never below 0. effort: the joint's rated torque, N m.
double MotorTorqueLimit(const ActuatorOptions& options, double omega, double stiffness,
                        double effort);

// The motor's friction at the joint: ratio x Coulomb (N m) and ratio^2 x viscous (N m s/rad),
// the motor's figures alone without a gearbox (gear_ratio 0).
double JointCoulombFriction(const ActuatorOptions& options);
double JointViscousFriction(const ActuatorOptions& options);

// The spring's deflection after the backlash dead band of total width `backlash` (rad): 0 within
// +-backlash/2, the rest beyond it.
double DeadBand(double deflection, double backlash);

class JointActuator {
 public:
  // dt: the physics step, s (> 0); effort: the joint's rated torque at stiffness 1, N m (> 0).
  JointActuator(const ActuatorOptions& options, double dt, double effort);

  // Holds the joint at angle: reference, motor side and history there.
  void Reset(double angle);
  // One physics step at time t (s): the setpoint (rad) and the link's angle and speed (rad,
  // rad/s), stiffness in [0, 1]. Returns the motor's command for the step.
  MotorCommand Step(double t, double setpoint, double angle, double speed, double stiffness);
  // The command for a joint at angle and speed coupled to the same motor side by a spring of its
  // own, after Step; the motor's torque bound applies to each branch.
  MotorCommand Drive(double angle, double speed, double stiffness) const;

  double MotorAngle() const { return motor_; }  // rad, the motor side after the gearbox
  // Whether the last Step was one of the board's updates (when it also reads its encoders).
  bool BoardUpdated() const { return updated_; }

 private:
  ActuatorOptions options_;
  double dt_;
  double effort_;
  std::vector<double> history_;  // ring of the last setpoints, one per physics step
  std::size_t newest_ = 0;
  double next_update_t_ = 0.0;
  bool started_ = false;
  double reference_ = 0.0;   // rad, what the board works towards
  double motor_ = 0.0;       // rad
  double motor_rate_ = 0.0;  // rad/s
  bool updated_ = false;
};

}  // namespace naowalk::sim
