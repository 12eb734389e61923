#include "naowalk/sim/ground_truth.hpp"

namespace naowalk::sim {

FootContact SummariseFootContact(std::span<const ContactPoint> contacts, int foot_link,
                                 const Iso3& X_W_sole) {
  FootContact out = SummariseFootContact(contacts, foot_link);
  if (out.normal_force > 0.0) out.p_S_cop = (X_W_sole.inverse() * out.p_W_cop).head<2>();
  return out;
}

FootContact SummariseFootContact(std::span<const ContactPoint> contacts, int foot_link) {
  FootContact out;
  Vec3 weighted = Vec3::Zero();
  for (const ContactPoint& c : contacts) {
    if (c.link != foot_link) continue;
    out.normal_force += c.normal_force;
    weighted += c.normal_force * c.p_W;
    ++out.points;
  }
  if (out.normal_force > 0.0) out.p_W_cop = weighted / out.normal_force;  // eq. 82
  return out;
}

bool ZmpFromMomentumRate(double mass, double gravity, const Vec3& p_W_com, const Vec3& dP_W,
                         const Vec3& dL_W, Vec3& p_W_zmp) {
  const Vec3 weight(0.0, 0.0, -mass * gravity);
  const Vec3 f = dP_W - weight;
  const Vec3 tau = dL_W - p_W_com.cross(weight);
  if (!(f.z() > 0.0)) return false;
  p_W_zmp = Vec3(-tau.y() / f.z(), tau.x() / f.z(), 0.0);
  return true;
}

}  // namespace naowalk::sim
