#pragma once
// Every subcommand of the naowalk executable registers itself on the root CLI11 app.
// When the subcommand is chosen its callback runs and stores the exit code
// (0 success, 1 the run failed (e.g. the robot fell), 2 bad input).

#include <CLI/CLI.hpp>

namespace naowalk::app {

// The process's exit codes.
enum ExitCode : int { kExitOk = 0, kExitFailed = 1, kExitBadInput = 2 };

// `naowalk plan`: writes the LIPM trajectory as CSV (plan_command.cpp).
void RegisterPlanCommand(CLI::App& root, int& exit_code);


// Parses the command line, runs the chosen subcommand and returns the process exit code.
// Errors are caught here only, and printed as one line on stderr.
int Main(int argc, char** argv);

}  // namespace naowalk::app
