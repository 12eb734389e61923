#pragma once
// `--config FILE` for a subcommand: a TOML file (toml++) whose top-level keys are the
// subcommand's long flags (steps = 4, speed-fraction = 0.7, measure = false). Each key is checked
// against the flag it names: a boolean for an on/off flag, an integer for an integer flag, a
// number for a real one, a string otherwise. CLI11 reads config files only for the top-level app,
// so the file is turned into flags placed right after the subcommand's name: flags given on the
// command line come later and win (options take the last value).
// A repeatable flag takes an array, one flag per element: `push = ["1.0:10,0", "3.0:0,8"]`. The
// balance walk's script is an array of tables, each a --command STEPS:VX,VY,OMEGA:
//   [[command]]
//   steps = 8
//   vx = 0.15
// Any other table ([name]) is refused by name.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace naowalk::app {

// args (argv without the program name) with every "--config FILE" / "--config=FILE" replaced by
// "--key=value" flags from FILE, inserted just after args[0], the subcommand of root whose flags
// the keys are. Throws InputError with FILE:LINE and the key for a file that cannot be read, a
// TOML syntax error, a duplicate key, a key that is no flag of the subcommand, a value of the
// wrong type and a table.
std::vector<std::string> ExpandConfigFile(const CLI::App& root,
                                          const std::vector<std::string>& args);

}  // namespace naowalk::app
