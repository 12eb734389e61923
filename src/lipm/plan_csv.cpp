#include "naowalk/lipm/plan_csv.hpp"

#include <cmath>
#include <iomanip>

#include "naowalk/common/error.hpp"

namespace naowalk::lipm {

namespace {

// Adding +0.0 turns -0 into 0, so the file never shows "-0".
void WriteVec(std::ostream& out, const Vec3& v) {
  out << ',' << v.x() + 0.0 << ',' << v.y() + 0.0 << ',' << v.z() + 0.0;
}

void WriteRow(std::ostream& out, const WalkSample& s) {
  out << s.t << ',' << s.step << ',' << Name(s.phase) << ',' << Name(s.support);
  WriteVec(out, s.p_W_torso);
  WriteVec(out, s.p_W_swing);
  WriteVec(out, s.v_W_torso);
  WriteVec(out, s.v_W_swing);
  WriteVec(out, s.p_W_support);
  WriteVec(out, s.p_S_torso);
  WriteVec(out, s.p_S_swing);
  out << '\n';
}

}  // namespace

std::string_view PlanCsvHeader() {
  return "t,step,phase,support,torso_x,torso_y,torso_z,swing_x,swing_y,swing_z,"
         "torso_vx,torso_vy,torso_vz,swing_vx,swing_vy,swing_vz,support_x,support_y,support_z,"
         "torso_x_S,torso_y_S,torso_z_S,swing_x_S,swing_y_S,swing_z_S";
}

void WritePlanCsv(const WalkPlan& plan, double rate_hz, std::ostream& out) {
  RequireFinite("rate", rate_hz);
  RequireInput(rate_hz > 0.0 && rate_hz <= 10000.0, "rate", "in (0, 10000] Hz", rate_hz);
  const double duration = plan.Duration();
  // The grid's last index; the small slack keeps t = Duration() on the grid despite rounding.
  const auto last = static_cast<long long>(std::floor(duration * rate_hz + 1e-9));
  out << PlanCsvHeader() << '\n' << std::setprecision(10);
  for (long long i = 0; i <= last; ++i) {
    WriteRow(out, plan.Sample(static_cast<double>(i) / rate_hz));
  }
  if (static_cast<double>(last) / rate_hz < duration - 1e-9) WriteRow(out, plan.Sample(duration));
}

}  // namespace naowalk::lipm
