#include "naowalk/control/three_mass_model.hpp"

#include "naowalk/common/error.hpp"

namespace naowalk::control {

void Validate(const ThreeMassModel& m) {
  RequireFinite("total mass", m.total);
  RequireInput(m.total > 0.0, "total mass", "> 0 kg", m.total);
  RequireFinite("leg mass", m.leg);
  RequireInput(m.leg >= 0.0 && 2.0 * m.leg < m.total, "leg mass", "in [0, total / 2) kg", m.leg);
  for (int i = 0; i < 3; ++i) RequireFinite("upper body centre of mass", m.p_torso_upper_com[i]);
}

// M c = M_u (p + R u) + m_l ((p + f_L) / 2 + (p + f_R) / 2)
//     = (M_u + m_l) p + M_u R u + (m_l / 2) (f_L + f_R).
Vec2 CenterOfMass(const ThreeMassModel& m, const Vec2& p_torso, const Mat3& R_torso,
                  const Vec2& p_left, const Vec2& p_right) {
  const Vec2 upper = (R_torso * m.p_torso_upper_com).head<2>();
  return ((m.Upper() + m.leg) * p_torso + m.Upper() * upper + 0.5 * m.leg * (p_left + p_right)) /
         m.total;
}

Vec2 TorsoForCenterOfMass(const ThreeMassModel& m, const Vec2& com, const Mat3& R_torso,
                          const Vec2& p_left, const Vec2& p_right) {
  const Vec2 upper = (R_torso * m.p_torso_upper_com).head<2>();
  return (m.total * com - m.Upper() * upper - 0.5 * m.leg * (p_left + p_right)) /
         (m.Upper() + m.leg);
}

double CenterOfMassHeight(const ThreeMassModel& m, double torso_height) {
  return ((m.Upper() + m.leg) * torso_height + m.Upper() * m.p_torso_upper_com.z()) / m.total;
}

}  // namespace naowalk::control
