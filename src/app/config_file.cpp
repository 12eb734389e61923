#include "config_file.hpp"

#include <toml++/toml.h>

#include <array>
#include <charconv>
#include <optional>
#include <sstream>

#include "naowalk/common/error.hpp"

namespace naowalk::app {

namespace {

// What a key's value must be, from the flag it names.
enum class Kind { kBoolean, kInteger, kNumber, kString };

Kind KindOf(const CLI::Option& option) {
  if (option.get_expected_min() == 0) return Kind::kBoolean;  // an on/off flag
  const std::string type = option.get_type_name();
  const std::string base = type.substr(0, type.find(':'));  // without a validator's name
  if (base == "INT" || base == "UINT") return Kind::kInteger;
  if (base == "FLOAT") return Kind::kNumber;
  return Kind::kString;
}

const char* Name(Kind kind) {
  switch (kind) {
    case Kind::kBoolean:
      return "a boolean (true or false)";
    case Kind::kInteger:
      return "an integer";
    case Kind::kNumber:
      return "a number";
    case Kind::kString:
      return "a string";
  }
  return "";
}

// The shortest text that reads back as value.
std::string NumberText(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

// The value of node as the flag's text, or nothing when node is not of that kind.
std::optional<std::string> ValueText(const toml::node& node, Kind kind) {
  switch (kind) {
    case Kind::kBoolean:
      if (const auto b = node.value_exact<bool>()) return *b ? "true" : "false";
      break;
    case Kind::kInteger:
      if (const auto i = node.value_exact<std::int64_t>()) return std::to_string(*i);
      break;
    case Kind::kNumber:
      if (const auto i = node.value_exact<std::int64_t>()) return std::to_string(*i);
      if (const auto d = node.value_exact<double>()) return NumberText(*d);
      break;
    case Kind::kString:
      if (const auto s = node.value_exact<std::string>()) return *s;
      break;
  }
  return std::nullopt;
}

std::string Where(const std::string& path, const toml::source_region& source) {
  return path + ":" + std::to_string(source.begin.line);
}

std::string TypeOf(const toml::node& node) {
  std::ostringstream text;
  text << node.type();
  return text.str();
}

toml::table Parse(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const std::string what(e.description());
    if (e.source().begin.line == 0) throw InputError("--config: cannot read '" + path + "'");
    throw InputError(Where(path, e.source()) + ": " + what);
  }
}

// The "--key=value" flags of the file at path, for the subcommand `command`.
std::vector<std::string> FlagsOf(const CLI::App& command, const std::string& path) {
  std::vector<std::string> flags;
  for (const auto& [toml_key, node] : Parse(path)) {
    const std::string key(toml_key.str());
    const std::string where = Where(path, node.source());
    if (node.is_table()) {
      throw InputError(where + ": table [" + key + "]: naowalk " + command.get_name() +
                       " reads no tables, only its flags as top-level keys");
    }
    const CLI::Option* option = command.get_option_no_throw("--" + key);
    if (option == nullptr || key == "config" || key == "help") {
      throw InputError(where + ": unknown key '" + key + "': not a flag naowalk " +
                       command.get_name() + " takes from a config file");
    }
    const Kind kind = KindOf(*option);
    const std::optional<std::string> value = ValueText(node, kind);
    if (!value) {
      throw InputError(where + ": " + key + " must be " + Name(kind) + ", got " + TypeOf(node));
    }
    flags.push_back("--" + key + "=" + *value);
  }
  return flags;
}

}  // namespace

std::vector<std::string> ExpandConfigFile(const CLI::App& root,
                                          const std::vector<std::string>& args) {
  std::vector<std::string> flags, rest;
  const std::vector<const CLI::App*> named = root.get_subcommands(
      [&](const CLI::App* sub) { return !args.empty() && sub->check_name(args.front()); });
  const CLI::App* command = named.empty() ? nullptr : named.front();
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::optional<std::string> path;
    if (args[i] == "--config" && i + 1 < args.size()) {
      path = args[++i];
    } else if (args[i].rfind("--config=", 0) == 0) {
      path = args[i].substr(9);
    }
    if (!path) {
      rest.push_back(args[i]);
    } else if (command == nullptr) {
      throw InputError("--config goes after a subcommand, e.g. naowalk walk --config FILE");
    } else {
      const std::vector<std::string> more = FlagsOf(*command, *path);
      flags.insert(flags.end(), more.begin(), more.end());
    }
  }
  if (flags.empty()) return rest;
  std::vector<std::string> out{rest.front()};
  out.insert(out.end(), flags.begin(), flags.end());
  out.insert(out.end(), rest.begin() + 1, rest.end());
  return out;
}

}  // namespace naowalk::app
