#include "naowalk/lipm/walk_params.hpp"

#include <catch2/catch.hpp>
#include <functional>
#include <limits>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/lipm/walk_plan.hpp"

using naowalk::InputError;
using naowalk::lipm::Validate;
using naowalk::lipm::WalkParams;
using naowalk::lipm::WalkPlan;

namespace {

// Validate(params changed by `edit`) must throw exactly `message`; so must WalkPlan's constructor.
void RequireRejected(const std::function<void(WalkParams&)>& edit, const std::string& message) {
  WalkParams params;
  edit(params);
  REQUIRE_THROWS_MATCHES(Validate(params), InputError, Catch::Message(message));
  REQUIRE_THROWS_MATCHES(WalkPlan(params), InputError, Catch::Message(message));
}

void RequireAccepted(const std::function<void(WalkParams&)>& edit) {
  WalkParams params;
  edit(params);
  REQUIRE_NOTHROW(Validate(params));
}

}  // namespace

TEST_CASE("The default parameters are valid and are the documented ones", "[lipm]") {
  const WalkParams p;
  REQUIRE_NOTHROW(Validate(p));
  CHECK(p.sx == 0.035);
  CHECK(p.sy == 0.05);
  CHECK(p.ts == 1.5);
  CHECK(p.td == 0.75);
  CHECK(p.zc == 0.30);
  CHECK(p.zm == 0.05);
  CHECK(p.y_off == 0.016);
  CHECK(p.g == 9.81);
  CHECK(p.steps == 8);
}

TEST_CASE("Out-of-range parameters are rejected with name, range and value", "[lipm]") {
  RequireRejected([](WalkParams& p) { p.ts = -1; }, "ts must be in [0.05, 300] s, got -1");
  RequireRejected([](WalkParams& p) { p.ts = 0.0; }, "ts must be in [0.05, 300] s, got 0");
  RequireRejected([](WalkParams& p) { p.ts = 300.5; }, "ts must be in [0.05, 300] s, got 300.5");
  RequireRejected([](WalkParams& p) { p.td = -0.1; }, "td must be in [0, 20] s, got -0.1");
  RequireRejected([](WalkParams& p) { p.td = 21; }, "td must be in [0, 20] s, got 21");
  RequireRejected([](WalkParams& p) { p.zc = 0; }, "zc must be in [0.01, 1] m, got 0");
  RequireRejected([](WalkParams& p) { p.zc = -0.3; }, "zc must be in [0.01, 1] m, got -0.3");
  // Positive but tiny: sqrt(g / zc) would overflow in the plan (found by fuzzing).
  RequireRejected([](WalkParams& p) { p.zc = 1e-310; }, "zc must be in [0.01, 1] m, got 1e-310");
  RequireRejected([](WalkParams& p) { p.sy = 0; }, "sy must be in (0, 0.5] m, got 0");
  RequireRejected([](WalkParams& p) { p.sx = -0.01; }, "sx must be in [0, 0.2] m, got -0.01");
  RequireRejected([](WalkParams& p) { p.zm = -0.01; }, "zm must be in [0, 0.2] m, got -0.01");
  RequireRejected([](WalkParams& p) { p.y_off = -0.001; },
                  "y_off must be in [0, 0.1] m, got -0.001");
  RequireRejected([](WalkParams& p) { p.g = 0; }, "g must be in [0.1, 100] m/s^2, got 0");
  RequireRejected([](WalkParams& p) { p.steps = 1; }, "steps must be in [2, 1000], got 1");
  RequireRejected([](WalkParams& p) { p.steps = 1001; }, "steps must be in [2, 1000], got 1001");
}

TEST_CASE("Non-finite parameters are rejected as not finite", "[lipm]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  RequireRejected([&](WalkParams& p) { p.sx = nan; }, "sx must be finite, got nan");
  RequireRejected([&](WalkParams& p) { p.ts = inf; }, "ts must be finite, got inf");
  RequireRejected([&](WalkParams& p) { p.g = -inf; }, "g must be finite, got -inf");
}

TEST_CASE("The ends of every range are accepted", "[lipm]") {
  RequireAccepted([](WalkParams& p) { p.ts = 0.05; });
  RequireAccepted([](WalkParams& p) { p.ts = 300; });
  RequireAccepted([](WalkParams& p) { p.td = 0; });
  RequireAccepted([](WalkParams& p) { p.td = 20; });
  RequireAccepted([](WalkParams& p) { p.sx = 0; });
  RequireAccepted([](WalkParams& p) { p.zm = 0; });
  RequireAccepted([](WalkParams& p) { p.y_off = 0; });
  RequireAccepted([](WalkParams& p) { p.zc = 1; });
  RequireAccepted([](WalkParams& p) { p.steps = 2; });
  RequireAccepted([](WalkParams& p) { p.steps = 1000; });
}
