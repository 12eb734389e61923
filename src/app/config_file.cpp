#include "config_file.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

#include "naowalk/common/error.hpp"

namespace naowalk::app {

namespace {

std::vector<std::string> FlagsOf(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("--config: cannot read '" + path + "': no such file");
  }
  std::vector<CLI::ConfigItem> items;
  try {
    items = CLI::ConfigTOML().from_file(path);
  } catch (const CLI::Error& e) {
    throw InputError("--config: '" + path + "' is not a TOML file of flags: " + e.what());
  }
  std::vector<std::string> flags;
  for (const CLI::ConfigItem& item : items) {
    if (item.name == "++" || item.name == "--") continue;  // section markers
    std::string value;
    for (const std::string& input : item.inputs) value += (value.empty() ? "" : ",") + input;
    flags.push_back("--" + item.fullname() + "=" + value);
  }
  return flags;
}

}  // namespace

std::vector<std::string> ExpandConfigFile(const std::vector<std::string>& args) {
  std::vector<std::string> flags, rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--config" && i + 1 < args.size()) {
      const std::vector<std::string> more = FlagsOf(args[++i]);
      flags.insert(flags.end(), more.begin(), more.end());
    } else if (args[i].rfind("--config=", 0) == 0) {
      const std::vector<std::string> more = FlagsOf(args[i].substr(9));
      flags.insert(flags.end(), more.begin(), more.end());
    } else {
      rest.push_back(args[i]);
    }
  }
  if (flags.empty() || rest.empty()) return rest.empty() ? args : rest;
  std::vector<std::string> out{rest.front()};
  out.insert(out.end(), flags.begin(), flags.end());
  out.insert(out.end(), rest.begin() + 1, rest.end());
  return out;
}

}  // namespace naowalk::app
