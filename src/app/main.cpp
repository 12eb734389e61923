#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "config_file.hpp"
#include "naowalk/common/error.hpp"

namespace naowalk::app {

int Main(int argc, char** argv) {
  CLI::App root{
      "naowalk: a NAO walking simulator (Bullet) running the LIPM walk of \"A walk for the Nao\".",
      "naowalk"};
  root.require_subcommand(1);
  int exit_code = kExitOk;
  // Subcommands register here.
  RegisterPlanCommand(root, exit_code);
  RegisterWalkCommand(root, exit_code);
  RegisterInfoCommand(root, exit_code);
  RegisterStandCommand(root, exit_code);
  RegisterRenderCommand(root, exit_code);
  try {
    // Reverse order: CLI11's vector form takes the last argument first.
    std::vector<std::string> args =
        ExpandConfigFile(root, std::vector<std::string>(argv + std::min(argc, 1), argv + argc));
    std::reverse(args.begin(), args.end());
    root.parse(args);
  } catch (const CLI::Success& e) {
    return root.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    std::cerr << "naowalk: " << e.what() << " (see naowalk --help)\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "naowalk: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "naowalk: error: " << e.what() << "\n";
    return kExitFailed;
  }
  return exit_code;
}

}  // namespace naowalk::app

int main(int argc, char** argv) { return naowalk::app::Main(argc, argv); }
