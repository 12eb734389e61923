#include "naowalk/kinematics/chain_reversal.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::kinematics {
namespace {

// RotZ(pi) RotX(pi) = diag(-1, 1, -1), written exactly (no cos(pi) round-off).
Iso3 FlipXZ() {
  Iso3 F = Iso3::Identity();
  F.linear().diagonal() << -1.0, 1.0, -1.0;
  return F;
}

}  // namespace

DhChain MoveFirstLinkIntoBase(const DhChain& chain) {
  DhChain result = chain;
  if (chain.joints.empty()) {
    return result;
  }
  DhParameters& first = result.joints.front();
  // Eq. 75: base_new = base RotX(alpha_1) TransX(a_1).
  result.base = chain.base * Eigen::AngleAxisd(first.alpha, Vec3::UnitX()) *
                Eigen::Translation3d(first.a, 0.0, 0.0);
  first.a = 0.0;
  first.alpha = 0.0;
  return result;
}

DhChain ReverseDhChain(const DhChain& chain) {
  RequireInput(!chain.joints.empty(), "DH joint count", "> 0", 0.0);
  const DhChain m = MoveFirstLinkIntoBase(chain);
  const std::size_t n = m.joints.size();
  const Iso3 F = FlipXZ();
  DhChain reversed;
  reversed.base = m.end.inverse() * F;  // eq. 74
  reversed.end = F * m.base.inverse();  // eq. 73
  reversed.joints.resize(n);
  reversed.joints[0] = DhParameters{0.0, 0.0, m.joints[n - 1].d, m.joints[n - 1].theta_offset};
  for (std::size_t i = 1; i < n; ++i) {
    reversed.joints[i].a = m.joints[n - i].a;                            // eq. 69
    reversed.joints[i].alpha = m.joints[n - i].alpha;                    // eq. 70
    reversed.joints[i].theta_offset = m.joints[n - 1 - i].theta_offset;  // eq. 71
    reversed.joints[i].d = m.joints[n - 1 - i].d;                        // eq. 72
  }
  return reversed;
}

}  // namespace naowalk::kinematics
