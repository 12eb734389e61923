#include "multibody_constraints.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

#include "solver_row.hpp"

namespace naowalk::sim {

namespace {
// Fraction of a limit overshoot removed per step.
constexpr double kLimitCorrection = 0.2;
// A limit row exists when the joint is closer to the bound than twice its travel in one step
// plus this slack, rad.
constexpr double kLimitSlack = 0.005;

// Softens a row whose impulse lambda must satisfy v' = b - c lambda: (A + c) lambda = b - J v,
// solved by Gauss-Seidel with mixing c / (A + c).
void Soften(btMultiBodySolverConstraint& r, double c) {
  if (!(r.m_jacDiagABInv > 0.0)) return;
  const double A = 1.0 / r.m_jacDiagABInv;
  r.m_rhs *= A / (A + c);
  r.m_rhsPenetration *= A / (A + c);
  r.m_cfm = c / (A + c);
  r.m_jacDiagABInv = 1.0 / (A + c);
}

// rad/s: below this joint speed Coulomb friction is regularised, proportional to the speed.
constexpr double kStictionSpeed = 0.01;

}  // namespace

JointSpaceConstraint::JointSpaceConstraint(btMultiBody* body, int link, int rows)
    : btMultiBodyConstraint(body, nullptr, link, -1, rows, false,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {}

void JointSpaceConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointSpaceConstraint::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* base = m_bodyA->getBaseCollider()) {
    return base->getIslandTag();
  }
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* link = m_bodyA->getLink(i).m_collider) {
      return link->getIslandTag();
    }
  }
  return -1;
}

btMultiBodySolverConstraint& JointSpaceConstraint::AddRow(btMultiBodyConstraintArray& rows,
                                                          btMultiBodyJacobianData& data,
                                                          const btContactSolverInfo& info, int row,
                                                          double desired_velocity, double lower,
                                                          double upper) {
  btMultiBodySolverConstraint& r = rows.expandNonInitializing();
  r.m_orgConstraint = this;
  r.m_orgDofIndex = row;
  r.m_relpos1CrossNormal.setZero();
  r.m_contactNormal1.setZero();
  r.m_relpos2CrossNormal.setZero();
  r.m_contactNormal2.setZero();
  r.m_angularComponentA.setZero();
  r.m_angularComponentB.setZero();
  r.m_solverBodyIdA = data.m_fixedBodyId;
  r.m_solverBodyIdB = data.m_fixedBodyId;
  if (mass_ != nullptr) {
    FillRow(r, data, jacobianA(row), desired_velocity, lower, upper);
    return r;
  }
  const btVector3 zero(0, 0, 0);
  fillMultiBodyConstraint(r, data, jacobianA(row), nullptr, zero, zero, zero, zero,
                          /*posError=*/0.0, info, lower, upper, /*angConstraint=*/false,
                          /*relaxation=*/1.0, /*isFriction=*/false, desired_velocity);
  return r;
}

void JointSpaceConstraint::FillRow(btMultiBodySolverConstraint& r, btMultiBodyJacobianData& data,
                                   const double* jacobian, double desired_velocity, double lower,
                                   double upper) const {
  r.m_multiBodyA = m_bodyA;
  r.m_multiBodyB = nullptr;
  r.m_linkA = m_linkA;
  r.m_linkB = -1;
  const int dofs = m_bodyA->getNumDofs() + 6;
  AllocateRowStorage(*m_bodyA, data, r);
  double* J = &data.m_jacobians[r.m_jacAindex];
  double* response = &data.m_deltaVelocitiesUnitImpulse[r.m_jacAindex];
  std::copy(jacobian, jacobian + dofs, J);
  mass_->Solve(J, response);
  const RowProducts products = ProjectRow(*m_bodyA, J, response);
  r.m_jacDiagABInv = products.J_response > SIMD_EPSILON ? 1.0 / products.J_response : 0.0;
  r.m_friction = 0.0;
  r.m_appliedImpulse = 0.0;
  r.m_appliedPushImpulse = 0.0;
  r.m_rhs = (desired_velocity - products.J_velocity) * r.m_jacDiagABInv;
  r.m_rhsPenetration = 0.0;
  r.m_cfm = 0.0;
  r.m_lowerLimit = lower;
  r.m_upperLimit = upper;
}

ServoMotorConstraint::ServoMotorConstraint(btMultiBody* body, int link,
                                           std::vector<std::pair<int, double>> coupled)
    : JointSpaceConstraint(body, link, 1), coupled_(std::move(coupled)) {}

void ServoMotorConstraint::Set(double setpoint, double setpoint_velocity, double stiffness,
                               double damping, double max_torque) {
  setpoint_ = setpoint;
  setpoint_velocity_ = setpoint_velocity;
  stiffness_ = stiffness;
  damping_ = damping;
  max_torque_ = max_torque;
}

void ServoMotorConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                btMultiBodyJacobianData& data,
                                                const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (!(max_torque_ > 0.0)) {
    m_data[0] = 0.0;  // no warm start from before the joint went free
    return;
  }
  // J = e_joint + sum m_i e_i; while the couplings hold, J v = s v with s = 1 + sum m_i^2.
  jacobianA(0)[DofColumn(m_linkA)] = 1.0;
  double s = 1.0;
  for (const auto& [link, multiplier] : coupled_) {
    jacobianA(0)[DofColumn(link)] = multiplier;
    s += multiplier * multiplier;
  }
  const double dt = info.m_timeStep;
  const double error = setpoint_ - m_bodyA->getJointPos(m_linkA);
  // With q' = q + dt v', the impulse lambda = tau dt satisfies v' = b - c lambda:
  const double gain = stiffness_ * dt + damping_;
  const double b = s * (stiffness_ * error + damping_ * setpoint_velocity_) / gain;
  const double c = s / (dt * gain);
  const double max_impulse = max_torque_ * dt;
  Soften(AddRow(rows, data, info, 0, b, -max_impulse, max_impulse), c);
}

ActiveLimitConstraint::ActiveLimitConstraint(btMultiBody* body, int link, double lower,
                                             double upper, double max_impulse)
    : JointSpaceConstraint(body, link, 2), lower_(lower), upper_(upper) {
  m_type = MULTIBODY_CONSTRAINT_LIMIT;
  m_maxAppliedImpulse = max_impulse;
}

void ActiveLimitConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                 btMultiBodyJacobianData& data,
                                                 const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const double dt = info.m_timeStep;
  const double q = m_bodyA->getJointPos(m_linkA);
  const double v = m_bodyA->getJointVel(m_linkA);
  const double reach = 2.0 * std::abs(v) * dt + kLimitSlack;
  // Row 0: C = q - lower >= 0 with J = +1; row 1: C = upper - q >= 0 with J = -1.
  const double gaps[2] = {q - lower_, upper_ - q};
  const double signs[2] = {1.0, -1.0};
  for (int row = 0; row < 2; ++row) {
    const double gap = gaps[row];
    if (gap > reach) {
      m_data[row] = 0.0;  // an inactive bound starts cold when it comes back
      continue;
    }
    jacobianA(row)[DofColumn(m_linkA)] = signs[row];
    // Approach no faster than closes the gap in this step; push an overshoot back gradually.
    const double desired = gap >= 0.0 ? -gap / dt : -kLimitCorrection * gap / dt;
    AddRow(rows, data, info, row, desired, 0.0, m_maxAppliedImpulse);
  }
}

MimicConstraint::MimicConstraint(btMultiBody* body, int mimic_link, int master_link,
                                 double multiplier, double offset, double max_impulse)
    : JointSpaceConstraint(body, mimic_link, 1),
      master_link_(master_link),
      multiplier_(multiplier),
      offset_(offset) {
  m_type = MULTIBODY_CONSTRAINT_GEAR;
  m_maxAppliedImpulse = max_impulse;
}

void MimicConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                           btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  jacobianA(0)[DofColumn(m_linkA)] = 1.0;
  jacobianA(0)[DofColumn(master_link_)] = -multiplier_;
  const double error =
      m_bodyA->getJointPos(m_linkA) - multiplier_ * m_bodyA->getJointPos(master_link_) - offset_;
  AddRow(rows, data, info, 0, -error / info.m_timeStep, -m_maxAppliedImpulse, m_maxAppliedImpulse);
}

JointFrictionConstraint::JointFrictionConstraint(btMultiBody* body, int link, double coulomb,
                                                 double viscous)
    : JointSpaceConstraint(body, link, 1), coulomb_(coulomb), viscous_(viscous) {}

void JointFrictionConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                                   btMultiBodyJacobianData& data,
                                                   const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  // One row: a damper of (coulomb + viscous |v|) / kStictionSpeed, saturated at the friction torque
  // coulomb + viscous |v| (v the joint's rate at the start of the step). Sliding, that is the
  // Coulomb and viscous torques; below kStictionSpeed it is regularised (a hard stop row chatters
  // against the contacts at small steps).
  const double dt = info.m_timeStep;
  const double bound = coulomb_ + viscous_ * std::abs(m_bodyA->getJointVel(m_linkA));
  if (!(bound > 0.0)) return;
  jacobianA(0)[DofColumn(m_linkA)] = 1.0;
  Soften(AddRow(rows, data, info, 0, 0.0, -bound * dt, bound * dt), kStictionSpeed / (bound * dt));
}

}  // namespace naowalk::sim
