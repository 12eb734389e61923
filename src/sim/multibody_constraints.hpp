#pragma once
// Joint-space constraints of one btMultiBody, written for this simulator (private to src/sim).
// Each row has a Jacobian on the robot only (no second body), so the solver computes the
// multibody's response once per row; the row asks for a joint-space velocity that the solver
// reaches with a bounded impulse (softened for the servo). Position errors are corrected through
// that velocity request.
//  - ServoMotorConstraint: the torque-limited tracking of a joint servo's setpoint.
//  - ActiveLimitConstraint: a revolute joint's position limits, as rows only near a limit.
//  - MimicConstraint: q_mimic = multiplier * q_master + offset as one exact row (a hard coupling).
//  - JointFrictionConstraint: Coulomb and viscous friction on one joint.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <utility>
#include <vector>

#include "multibody_mass_matrix.hpp"

namespace naowalk::sim {

// Shared plumbing: one-body rows, island bookkeeping.
class JointSpaceConstraint : public btMultiBodyConstraint {
 public:
  JointSpaceConstraint(btMultiBody* body, int link, int rows);
  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void debugDraw(btIDebugDraw*) override {}
  // Rows take the robot's response from this mass matrix (kept current by the solver, see
  // robot_constraint_solver.hpp) instead of Bullet's articulated-body sweep; null: Bullet's.
  void UseMassMatrix(const MultiBodyMassMatrix* mass) { mass_ = mass; }

 protected:
  // Appends a row with this constraint's jacobianA(row), asking J qdot = desired_velocity with an
  // impulse in [lower, upper] (N m s); returns it.
  btMultiBodySolverConstraint& AddRow(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info, int row,
                                      double desired_velocity, double lower, double upper);
  // Index of a link's joint velocity inside the multibody's velocity vector.
  int DofColumn(int link) const { return 6 + m_bodyA->getLink(link).m_dofOffset; }

 private:
  // fillMultiBodyConstraint for a one-body row without position error, response from mass_.
  void FillRow(btMultiBodySolverConstraint& r, btMultiBodyJacobianData& data,
               const double* jacobian, double desired_velocity, double lower, double upper) const;

  const MultiBodyMassMatrix* mass_ = nullptr;
};

// Torque-limited PD on one revolute joint, integrated implicitly (stable for any gains):
// tau = K (q_sp - q') + D (v_sp - v') with q', v' the joint's angle and rate at the end of the
// step, |tau| <= max_torque. A soft row (constraint force mixing) solves it together with the
// contacts. No row when max_torque is 0 (the joint is free). Joints that mimic this one
// (q_i = m_i q) are driven by the same motor: the row's generalized force acts on this joint and
// m_i times on each of them, so their coupling rows only carry what differs between them.
class ServoMotorConstraint : public JointSpaceConstraint {
 public:
  // coupled: (Bullet link, multiplier m_i) of the joints that mimic this one.
  ServoMotorConstraint(btMultiBody* body, int link,
                       std::vector<std::pair<int, double>> coupled = {});
  // Setpoint (rad), setpoint rate (rad/s), stiffness K (N m/rad, > 0), damping D (N m s/rad,
  // >= 0) and torque bound (N m) for the next step.
  void Set(double setpoint, double setpoint_velocity, double stiffness, double damping,
           double max_torque);
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  // The torque applied in the last step, N m.
  double Torque(double dt) const { return max_torque_ > 0.0 ? m_data[0] / dt : 0.0; }

 private:
  double setpoint_ = 0.0;
  double setpoint_velocity_ = 0.0;
  double stiffness_ = 1.0;
  double damping_ = 0.0;
  double max_torque_ = 0.0;
  std::vector<std::pair<int, double>> coupled_;
};

// lower <= q <= upper on one revolute joint. A bound gets a (unilateral) row only when the joint
// could reach it within the step; the row lets the joint approach the bound exactly up to it and
// pushes it back by a fifth of any overshoot per step.
class ActiveLimitConstraint : public JointSpaceConstraint {
 public:
  ActiveLimitConstraint(btMultiBody* body, int link, double lower, double upper,
                        double max_impulse);
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double lower_;
  double upper_;
};

// q_mimic - multiplier * q_master - offset = 0, one bilateral row; the position error is removed
// within one step.
class MimicConstraint : public JointSpaceConstraint {
 public:
  MimicConstraint(btMultiBody* body, int mimic_link, int master_link, double multiplier,
                  double offset, double max_impulse);
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  int master_link_;
  double multiplier_;
  double offset_;
};

// Friction in one revolute joint's drivetrain, integrated implicitly: one row that opposes the
// joint's motion with at most coulomb + viscous |v| (v its rate at the start of the step), and in
// proportion to the speed below 0.01 rad/s, where a real gear train creeps. No row when both
// figures are 0.
class JointFrictionConstraint : public JointSpaceConstraint {
 public:
  JointFrictionConstraint(btMultiBody* body, int link, double coulomb, double viscous);
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  double coulomb_;  // N m
  double viscous_;  // N m s/rad
};

}  // namespace naowalk::sim
