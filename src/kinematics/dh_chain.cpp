#include "naowalk/kinematics/dh_chain.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::kinematics {

void AppendDhChain(const DhChain& source, std::span<const int> alias_of, Chain& chain) {
  RequireInput(alias_of.empty() || alias_of.size() == source.joints.size(), "alias_of size",
               "0 or the DH joint count", static_cast<double>(alias_of.size()));
  chain.AddStatic(source.base);
  for (std::size_t i = 0; i < source.joints.size(); ++i) {
    if (alias_of.empty() || alias_of[i] < 0) {
      chain.AddRevolute(source.joints[i]);
    } else {
      chain.AddAlias(source.joints[i], alias_of[i]);
    }
  }
  chain.AddStatic(source.end);
}

Chain ToChain(const DhChain& source) {
  Chain chain;
  AppendDhChain(source, {}, chain);
  chain.AddEndEffector();
  return chain;
}

}  // namespace naowalk::kinematics
