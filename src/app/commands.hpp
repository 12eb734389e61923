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

// naowalk info [--urdf FILE]: links, joints with limits, total mass, CoM at the zero pose.
void RegisterInfoCommand(CLI::App& root, int& exit_code);

// naowalk stand [--duration S] [--urdf FILE] [--out DIR]: hold the standing pose in simulation.
void RegisterStandCommand(CLI::App& root, int& exit_code);

// `naowalk render`: re-renders a walk from its LCM log to an MP4 and/or PNG frames
// (render_command.cpp).
void RegisterRenderCommand(CLI::App& root, int& exit_code);

// `naowalk walk`: the simulated walk, the main job (walk_command.cpp).
void RegisterWalkCommand(CLI::App& root, int& exit_code);

// Parses the command line, runs the chosen subcommand and returns the process exit code.
// Errors are caught here only, and printed as one line on stderr.
int Main(int argc, char** argv);

}  // namespace naowalk::app
