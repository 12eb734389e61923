// `naowalk plan`: writes the LIPM walking trajectory (paper §2) as CSV.

#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/lipm/plan_csv.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "walk_params_options.hpp"

namespace naowalk::app {

namespace {

struct PlanOptions {
  lipm::WalkParams params;
  double rate_hz = 50.0;
  std::string csv;
};

void RunPlan(const PlanOptions& options) {
  const lipm::WalkPlan plan(options.params);
  if (options.csv == "-") {
    lipm::WritePlanCsv(plan, options.rate_hz, std::cout);
    std::cout.flush();
    return;
  }
  std::ofstream file(options.csv);
  if (!file) throw InputError("--csv: cannot open '" + options.csv + "' for writing");
  lipm::WritePlanCsv(plan, options.rate_hz, file);
  file.close();
  if (!file) throw std::runtime_error("--csv: writing '" + options.csv + "' failed");
}

}  // namespace

void RegisterPlanCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "plan",
      "Plan the LIPM walk (paper §2: first step, normal steps, last step, pose B to pose B) and "
      "write it as CSV, one row per sample: time, step, phase, support foot, then torso and swing "
      "foot in the world frame (origin: ground below the torso's start) and in the support-sole "
      "frame, metres and m/s.");
  auto options = std::make_shared<PlanOptions>();
  AddWalkParamsOptions(*cmd, options->params);
  cmd->add_option("--rate", options->rate_hz, "Samples per second of the CSV [Hz]")
      ->capture_default_str();
  cmd->add_option("--csv", options->csv, "Output file, or - for standard output")
      ->required()
      ->type_name("FILE|-");
  cmd->callback([options, &exit_code] {
    RunPlan(*options);
    exit_code = kExitOk;
  });
}

}  // namespace naowalk::app
