#pragma once
// The one translation between a run's settings and walk_params_t (NAOWALK_PARAMS), both ways:
// the walk publishes it once, `naowalk render` reads the plan back from it.

#include <cstdint>

#include "naowalk/control/controller_options.hpp"
#include "naowalk/lipm/walk_params.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "naowalk/walk_params_t.hpp"

namespace naowalk::lcm_io {

// The plan, the controller and the simulation's settings of a run at utime (µs).
void FillParams(const lipm::WalkParams& walk, const control::ControllerOptions& controller,
                const sim::SimOptions& sim, std::int64_t utime, naowalk::walk_params_t& msg);

// The plan's parameters (paper §2) of a logged walk, as FillParams wrote them. Not checked here:
// lipm::WalkPlan checks them.
lipm::WalkParams WalkParamsOf(const naowalk::walk_params_t& msg);

}  // namespace naowalk::lcm_io
