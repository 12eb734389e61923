#include "naowalk/common/sandbox.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

using naowalk::RunSandboxed;
using naowalk::SandboxLimits;
using naowalk::SandboxOutcome;

TEST_CASE("The sandbox hands back what the child's work returned, byte for byte", "[common]") {
  std::string big(300000, '\0');  // more than a pipe holds at once
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 251);
  const auto result = RunSandboxed([&] { return big; });
  CHECK(result.outcome == SandboxOutcome::kReturned);
  CHECK(result.bytes == big);
  CHECK(RunSandboxed([] { return std::string(); }).outcome == SandboxOutcome::kReturned);
}

TEST_CASE("The sandbox reports the work's exception by its message", "[common]") {
  const auto result = RunSandboxed([]() -> std::string { throw std::runtime_error("bad bytes"); });
  CHECK(result.outcome == SandboxOutcome::kThrew);
  CHECK(result.failure == "bad bytes");
  CHECK(result.bytes.empty());
}

TEST_CASE("A crash, a runaway allocation or a hang in the sandbox leaves this process running",
          "[common]") {
  const auto crashed = RunSandboxed([]() -> std::string { std::abort(); });
  CHECK(crashed.outcome == SandboxOutcome::kAborted);
  CHECK_THAT(crashed.failure, Catch::Contains("crashed"));

  SandboxLimits small;
  small.memory_bytes = std::size_t{256} << 20;
  const auto greedy = RunSandboxed(
      [] {
        std::vector<char> huge(std::size_t{2} << 30, 'x');  // 2 GiB, touched
        return std::string(1, huge.back());
      },
      small);
  CHECK(greedy.outcome == SandboxOutcome::kAborted);
  CHECK_THAT(greedy.failure, Catch::Contains("memory"));
  // Within the cap the same work runs.
  const auto modest = RunSandboxed(
      [] {
        std::vector<char> some(std::size_t{64} << 20, 'y');
        return std::string(1, some.back());
      },
      small);
  CHECK(modest.outcome == SandboxOutcome::kReturned);
  CHECK(modest.bytes == "y");

  SandboxLimits brief;
  brief.timeout_s = 0.3;
  const auto hung = RunSandboxed(
      [] {
        for (;;) pause();
        return std::string();
      },
      brief);
  CHECK(hung.outcome == SandboxOutcome::kAborted);
  CHECK(hung.failure == "took longer than 0.3 s");
}
