#pragma once
// `--config FILE` for a subcommand: a TOML file whose keys are the subcommand's long flags
// (steps = 4, speed-fraction = 0.7, measure = false). CLI11 reads config files only for the
// top-level app, so the file is turned into flags placed right after the subcommand's name:
// flags given on the command line come later and win (options take the last value).

#include <string>
#include <vector>

namespace naowalk::app {

// args (argv without the program name) with every "--config FILE" / "--config=FILE" replaced by
// "--key=value" flags from FILE, inserted just after args[0] (the subcommand). Throws
// InputError naming the file when it cannot be read or is not TOML; unknown keys become unknown
// flags, which the parser rejects by name.
std::vector<std::string> ExpandConfigFile(const std::vector<std::string>& args);

}  // namespace naowalk::app
