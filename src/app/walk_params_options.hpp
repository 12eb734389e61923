#pragma once
// The trajectory flags shared by `naowalk plan` and `naowalk walk` (paper §2.2 parameters).

#include <CLI/CLI.hpp>

#include "naowalk/lipm/walk_params.hpp"

namespace naowalk::app {

// Adds --sx --sy --ts --td --zc --zm --y-off --g --steps, bound to params (defaults shown).
void AddWalkParamsOptions(CLI::App& command, lipm::WalkParams& params);

}  // namespace naowalk::app
