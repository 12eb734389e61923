#pragma once
// A chain as the NAO documentation gives it (paper §3.2.2): a base transform T^b_0, n DH joints
// and an end transform T^n_e, F_be(q) = T^b_0 F(q) T^n_e (eq. 64). Joint i is driven by
// variable i. AppendDhChain turns it into a Chain with static joints for the base and end
// transforms (the form used in production).

#include <span>
#include <vector>

#include "naowalk/common/types.hpp"
#include "naowalk/kinematics/chain.hpp"
#include "naowalk/kinematics/dh.hpp"

namespace naowalk::kinematics {

// Base transform, DH joints, end transform (eq. 64).
struct DhChain {
  Iso3 base = Iso3::Identity();      // T^b_0: pose of DH frame 0 in the chain's base frame b
  std::vector<DhParameters> joints;  // joint i: T^{i-1}_i(q_i), eq. 52
  Iso3 end = Iso3::Identity();       // T^n_e: pose of the end-effector frame e in DH frame n
};

// Appends source to chain as static(base), the DH joints, static(end). alias_of is empty (every
// joint gets a new variable) or has one entry per joint: -1 for a new variable, otherwise the
// existing chain variable the joint is an alias of. Returns nothing; the chain's variables grow
// in joint order. Throws InputError on a size mismatch or a full chain.
void AppendDhChain(const DhChain& source, std::span<const int> alias_of, Chain& chain);

// The Chain of source alone (AppendDhChain with no aliases) with its end frame as end effector 0.
Chain ToChain(const DhChain& source);

}  // namespace naowalk::kinematics
