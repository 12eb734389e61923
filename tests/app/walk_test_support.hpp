#pragma once
// Helpers of the end-to-end walk tests: run the built naowalk (NAOWALK_EXE) from the source
// folder with its output captured, and read what it wrote.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

#include "render_test_support.hpp"

namespace naowalk::testing {

struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs naowalk with args (from the source folder, where urdf/ is), capturing stdout and stderr;
// env is prepended to the command (e.g. "PATH=/nonexistent").
inline Run Naowalk(const TempDir& dir, const std::string& args, const std::string& env = "") {
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  const std::string command = "cd '" + std::string(NAOWALK_SOURCE_DIR) + "' && " + env + " '" +
                              std::string(NAOWALK_EXE) + "' " + args + " >'" + out + "' 2>'" + err +
                              "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(out), ReadText(err)};
}

// A number of summary.json by key.
inline double JsonNumber(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": ([-+0-9.eE]+|true|false)");
  std::smatch match;
  REQUIRE(std::regex_search(json, match, pattern));
  if (match[1] == "true") return 1.0;
  if (match[1] == "false") return 0.0;
  return std::stod(match[1]);
}

inline std::string WalkArgs(const TempDir& dir, const std::string& extra) {
  return "walk --quiet --out '" + dir.path().string() + "' --log '" + dir.File("walk.lcmlog") +
         "' " + extra;
}

// A walk whose flags are bad: exit 2 and one line on stderr holding message.
struct RefusedWalk {
  std::string args;
  std::string message;
};

// Runs `naowalk walk` with each case's flags and checks that it is refused with its message.
template <std::size_t N>
void CheckRefused(const TempDir& dir, const RefusedWalk (&cases)[N]) {
  for (const RefusedWalk& c : cases) {
    const Run run = Naowalk(dir, WalkArgs(dir, c.args));
    INFO(c.args << " -> " << run.err);
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(c.message) != std::string::npos);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  }
}

}  // namespace naowalk::testing
