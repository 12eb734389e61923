#include "naowalk/control/walk_command.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "naowalk/common/error.hpp"

namespace naowalk::control {
namespace {

TEST_CASE("commands and scripts beyond the limits are refused by name", "[control]") {
  CHECK_THROWS_WITH(Validate(WalkCommand{0.31, 0.0, 0.0}, CommandLimits{}, "--"),
                    Catch::Contains("--vx must be in [-0.1, 0.3] m/s, got 0.31"));
  CHECK_THROWS_WITH(Validate(std::vector<CommandSegment>{}, CommandLimits{}),
                    Catch::Contains("walk commands must be at least one"));
  CHECK_THROWS_WITH(Validate({{3, {0.1, 0.0, 0.0}}, {2, {0.0, 0.0, -1.5}}}, CommandLimits{}),
                    Catch::Contains("command 2 omega must be in [-1, 1] rad/s"));
  CHECK_NOTHROW(Validate({{3, {0.3, -0.2, 1.0}}}, CommandLimits{}));
}

}  // namespace
}  // namespace naowalk::control
