#include "naowalk/lcm_io/balance_message.hpp"

namespace naowalk::lcm_io {

namespace {

void Copy(const Vec2& v, double (&out)[2]) {
  out[0] = v.x();
  out[1] = v.y();
}

void Copy(const control::GroundPose& pose, double (&out)[3]) {
  out[0] = pose.x;
  out[1] = pose.y;
  out[2] = pose.yaw;
}

}  // namespace

void FillBalance(const control::BalanceRecord& r, const sim::GroundTruth& truth, double omega,
                 std::int64_t utime, naowalk::balance_state_t& msg) {
  msg.utime = utime;
  msg.command[0] = r.command.vx;
  msg.command[1] = r.command.vy;
  msg.command[2] = r.command.omega;
  Copy(r.body, msg.body_W);
  Copy(r.support, msg.support_W);
  Copy(r.landing, msg.landing_W);
  msg.num_planned = static_cast<std::int32_t>(r.planned.size());
  msg.planned_W.resize(r.planned.size());
  msg.planned_foot.resize(r.planned.size());
  for (std::size_t i = 0; i < r.planned.size(); ++i) {
    msg.planned_W[i].resize(3);
    msg.planned_W[i][0] = r.planned[i].landing.x;
    msg.planned_W[i][1] = r.planned[i].landing.y;
    msg.planned_W[i][2] = r.planned[i].landing.yaw;
    msg.planned_foot[i] = static_cast<std::int8_t>(r.planned[i].foot);
  }
  Copy(r.zmp_reference, msg.zmp_reference_W);
  Copy(r.com, msg.com_model_W);
  Copy(r.com_velocity, msg.com_velocity_model_W);
  Copy(r.dcm, msg.dcm_model_W);
  Copy(r.estimate.p_W, msg.torso_estimate_W);
  Copy(r.estimate.v_W, msg.torso_velocity_estimate_W);
  Copy(r.estimate.dcm_W, msg.dcm_estimate_W);
  msg.attitude_estimate[0] = r.estimate.roll;
  msg.attitude_estimate[1] = r.estimate.pitch;
  Copy(Vec2(truth.X_W_torso.translation().head<2>()), msg.torso_true_W);
  Copy(Vec2(truth.p_W_com.head<2>()), msg.com_true_W);
  Copy(Vec2(truth.v_W_com.head<2>()), msg.com_velocity_true_W);
  Copy(Vec2(truth.p_W_com.head<2>() + truth.v_W_com.head<2>() / omega), msg.dcm_true_W);
  Copy(r.dcm_error, msg.dcm_error_W);
  Copy(r.step_shift, msg.step_shift_W);
  msg.ankle_pitch_feedback = r.ankle_pitch;
  msg.ankle_roll_feedback = r.ankle_roll;
  msg.swing_load = r.swing_load;
  msg.touched_down = r.touched_down;
}

}  // namespace naowalk::lcm_io
