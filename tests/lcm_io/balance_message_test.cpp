#include "naowalk/lcm_io/balance_message.hpp"

#include <catch2/catch.hpp>

#include "naowalk/walk_state_t.hpp"

namespace naowalk::lcm_io {
namespace {

TEST_CASE("a balance record becomes balance_state_t, the truth's capture point beside it",
          "[lcm_io]") {
  control::BalanceRecord r;
  r.command = {0.2, -0.05, 0.3};
  r.landing = {0.1, -0.05, 0.2};
  r.planned = {{Foot::kLeft, {0.2, 0.05, 0.3}}, {Foot::kRight, {0.3, -0.05, 0.4}}};
  r.estimate.p_W = Vec2(0.01, 0.02);
  r.estimate.dcm_W = Vec2(0.03, 0.04);
  r.step_shift = Vec2(0.02, 0.0);
  r.touched_down = true;
  sim::GroundTruth truth;
  truth.p_W_com = Vec3(0.1, 0.2, 0.25);
  truth.v_W_com = Vec3(0.5, -1.0, 0.0);
  naowalk::balance_state_t msg;
  FillBalance(r, truth, 5.0, 1234, msg);
  CHECK(msg.utime == 1234);
  CHECK(msg.command[2] == 0.3);
  CHECK(msg.landing_W[2] == 0.2);
  REQUIRE(msg.num_planned == 2);
  CHECK(msg.planned_W[1][0] == 0.3);
  CHECK(msg.planned_foot[1] == naowalk::walk_state_t::FOOT_RIGHT);
  CHECK(msg.dcm_estimate_W[1] == 0.04);
  CHECK(msg.step_shift_W[0] == 0.02);
  CHECK(msg.touched_down);
  // xi = c + c' / omega of the true centre of mass.
  CHECK(msg.dcm_true_W[0] == Approx(0.1 + 0.5 / 5.0));
  CHECK(msg.dcm_true_W[1] == Approx(0.2 - 1.0 / 5.0));
  // Fewer footsteps next time: the message shrinks with them.
  r.planned.pop_back();
  FillBalance(r, truth, 5.0, 1235, msg);
  CHECK(msg.num_planned == 1);
  CHECK(msg.planned_W.size() == 1);
}

}  // namespace
}  // namespace naowalk::lcm_io
