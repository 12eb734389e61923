#pragma once
// Reversing a DH chain (paper §3.2.2, "Reverse DH-Parameters", eqs. 69-75): the chain from the
// end-effector frame back to the base frame, itself in DH form, so the support leg can serve as
// the sole -> torso part of the foot-to-foot chain.

#include "naowalk/kinematics/dh_chain.hpp"

namespace naowalk::kinematics {

// Eq. 75: the same chain with a_1 = alpha_1 = 0, the first joint's RotX(alpha_1) TransX(a_1)
// moved into the base transform. (The paper prints T_x(alpha_1) R_x(a_1), arguments swapped.)
DhChain MoveFirstLinkIntoBase(const DhChain& chain);

// Eqs. 69-74 after eq. 75: the reversed chain, whose pose is the inverse of the original's for
// the same joint angles. Joint i of the result is driven by variable n-1-i of the original
// (0-based), with the same sign and theta offset (eq. 71). With F = RotZ(pi) RotX(pi):
// a'_1 = alpha'_1 = 0, d'_1 = d_n; a'_i = a_(n+2-i), alpha'_i = alpha_(n+2-i) (eqs. 69-70) and
// theta'_i = theta_(n+1-i), d'_i = d_(n+1-i) (eqs. 71-72); end' = F base^-1 (eq. 73),
// base' = end^-1 F (eq. 74).
DhChain ReverseDhChain(const DhChain& chain);

}  // namespace naowalk::kinematics
