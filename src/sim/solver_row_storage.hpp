#pragma once
// Space for one constraint row on a single multibody in Bullet's solver data (private to
// src/sim): the row's Jacobian and response vectors and the multibody's velocity-change vector,
// allocated as Bullet's own row setup does.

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

}  // namespace naowalk::sim
