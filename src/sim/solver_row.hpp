#pragma once
// One constraint row on a single multibody in Bullet's solver data (private to src/sim): its
// storage, allocated as Bullet's own row setup does, and the products the row's setup needs.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodySolverConstraint.h>

namespace naowalk::sim {

// Sets row.m_deltaVelAindex (the body's velocity-change vector, added on its first row) and
// row.m_jacAindex (zeroed Jacobian and response vectors of 6 + dof entries each).
inline void AllocateRowStorage(btMultiBody& body, btMultiBodyJacobianData& data,
                               btMultiBodySolverConstraint& row) {
  const int dofs = body.getNumDofs() + 6;
  row.m_deltaVelAindex = body.getCompanionId();
  if (row.m_deltaVelAindex < 0) {
    row.m_deltaVelAindex = data.m_deltaVelocities.size();
    body.setCompanionId(row.m_deltaVelAindex);
    data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + dofs);
  }
  row.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(data.m_jacobians.size() + dofs);
  data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + dofs);
}

// A row's J M^-1 J^T (with response = M^-1 J^T) and J u (u the body's velocities now).
struct RowProducts {
  double J_response = 0.0;
  double J_velocity = 0.0;
};

inline RowProducts ProjectRow(const btMultiBody& body, const double* jacobian,
                              const double* response) {
  RowProducts out;
  const double* u = body.getVelocityVector();
  for (int i = 0; i < body.getNumDofs() + 6; ++i) {
    out.J_response += jacobian[i] * response[i];
    out.J_velocity += jacobian[i] * u[i];
  }
  return out;
}

}  // namespace naowalk::sim
