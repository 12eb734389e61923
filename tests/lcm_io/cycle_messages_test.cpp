#include "naowalk/lcm_io/cycle_messages.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

namespace naowalk::lcm_io {
namespace {

using stability::MarginStatus;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

stability::StabilityResult Result(MarginStatus status, double margin_m) {
  stability::StabilityResult result{};
  result.status = status;
  result.margin_m = margin_m;
  return result;
}

TEST_CASE("every margin status reaches stability_t as it is", "[lcm_io]") {
  CHECK(StatusOf(Result(MarginStatus::kNotMeasured, kNaN)) ==
        naowalk::stability_t::STATUS_NOT_MEASURED);
  CHECK(StatusOf(Result(MarginStatus::kNoForce, kNaN)) == naowalk::stability_t::STATUS_NO_CONTACT);
  CHECK(StatusOf(Result(MarginStatus::kDegenerateSupport, -0.01)) ==
        naowalk::stability_t::STATUS_DEGENERATE_SUPPORT);
  CHECK(StatusOf(Result(MarginStatus::kOk, 0.01)) == naowalk::stability_t::STATUS_STABLE);
  CHECK(StatusOf(Result(MarginStatus::kOk, 0.0)) == naowalk::stability_t::STATUS_UNSTABLE);
  CHECK(StatusOf(Result(MarginStatus::kOk, -0.01)) == naowalk::stability_t::STATUS_UNSTABLE);
}

TEST_CASE("a cycle that did not measure is published as zeros with STATUS_NOT_MEASURED",
          "[lcm_io]") {
  control::CycleRecord record;  // stability status kNotMeasured by default
  record.stability.cop_S = Vec2::Constant(kNaN);
  record.stability.margin_m = kNaN;
  control::CycleTruth truth;
  truth.cop_S = Vec2(0.01, -0.02);
  truth.margin_m = 0.03;
  naowalk::stability_t msg;
  msg.num_aos_points = 2;  // left over from an earlier cycle
  msg.aos_S = {{1.0, 1.0}, {2.0, 2.0}};
  FillStability(record, truth, 20000, msg);
  CHECK(msg.utime == 20000);
  CHECK(msg.status == naowalk::stability_t::STATUS_NOT_MEASURED);
  CHECK(msg.num_aos_points == 0);
  CHECK(msg.aos_S.empty());
  CHECK(msg.cop_S[0] == 0.0);
  CHECK(msg.margin == 0.0);
  // The truth is published whether or not the robot measured.
  CHECK(msg.cop_gt_S[0] == 0.01);
  CHECK(msg.cop_gt_S[1] == -0.02);
  CHECK(msg.margin_gt == 0.03);
}

TEST_CASE("a measured cycle publishes its CoP, hull and margin; no force gives no CoP",
          "[lcm_io]") {
  control::CycleRecord record;
  record.stability.status = MarginStatus::kOk;
  record.stability.cop_S = Vec2(0.02, 0.01);
  record.stability.margin_m = 0.015;
  record.stability.hull_size = 3;
  record.stability.hull_S[0] = Vec2(0.0, 0.0);
  record.stability.hull_S[1] = Vec2(0.1, 0.0);
  record.stability.hull_S[2] = Vec2(0.0, 0.1);
  record.fsr[2] = 4.5;
  naowalk::stability_t msg;
  FillStability(record, control::CycleTruth{}, 0, msg);
  CHECK(msg.status == naowalk::stability_t::STATUS_STABLE);
  CHECK(msg.cop_S[0] == 0.02);
  CHECK(msg.margin == 0.015);
  REQUIRE(msg.num_aos_points == 3);
  CHECK(msg.aos_S[1][0] == 0.1);
  CHECK(msg.fsr[2] == 4.5);

  record.stability = Result(MarginStatus::kNoForce, kNaN);
  record.stability.cop_S = Vec2::Constant(kNaN);
  FillStability(record, control::CycleTruth{}, 0, msg);
  CHECK(msg.status == naowalk::stability_t::STATUS_NO_CONTACT);
  CHECK(msg.cop_S[0] == 0.0);
  CHECK(msg.margin == 0.0);
}

TEST_CASE("utime rounds simulated seconds to the nearest microsecond", "[lcm_io]") {
  CHECK(ToUtime(0.0) == 0);
  CHECK(ToUtime(0.5200004) == 520000);
  CHECK(ToUtime(0.0200006) == 20001);
}

TEST_CASE("the truth message carries the simulation's poses, forces and CoPs", "[lcm_io]") {
  sim::GroundTruth truth;
  truth.X_W_torso.translation() = Vec3(0.1, 0.2, 0.3);
  truth.feet[1].normal_force = 20.0;
  truth.feet[1].points = 4;
  truth.feet[1].p_W_cop = Vec3(0.05, -0.05, 0.0);
  truth.total_normal_force = 20.0;
  truth.p_W_cop = Vec3(0.05, -0.05, 0.0);
  truth.feet[0].p_W_cop = Vec3(9.0, 9.0, 9.0);  // no force on the left foot: not published
  naowalk::sim_truth_t msg;
  FillTruth(truth, 7, msg);
  CHECK(msg.utime == 7);
  CHECK(msg.p_W_torso[2] == 0.3);
  CHECK(msg.q_W_torso[0] == 1.0);
  CHECK(msg.foot_force[1] == 20.0);
  CHECK(msg.foot_points[1] == 4);
  CHECK(msg.cop_W_foot[1][0] == 0.05);
  CHECK(msg.cop_W_foot[0][0] == 0.0);
  CHECK(msg.cop_W[1] == -0.05);
}

}  // namespace
}  // namespace naowalk::lcm_io
