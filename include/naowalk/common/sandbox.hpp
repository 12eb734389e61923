#pragma once
// A call into a third-party parser that must not take naowalk down with it: the work runs in a
// forked child process, with a cap on the memory it may take and a deadline, and hands back the
// bytes it produced through a pipe. A crash, a runaway allocation or a hang of the library then
// comes back as a failure the caller can turn into an InputError naming the file.

#include <cstddef>
#include <functional>
#include <string>

namespace naowalk {

struct SandboxLimits {
  std::size_t memory_bytes = std::size_t{1} << 30;  // address space the child may add, bytes
  double timeout_s = 10.0;                          // s until the child is killed
};

enum class SandboxOutcome {
  kReturned,  // bytes: what the work returned
  kThrew,     // failure: the what() of the exception the work threw
  kAborted,   // failure: how the child ended (crashed, out of memory or time, no child)
};

struct SandboxResult {
  SandboxOutcome outcome = SandboxOutcome::kAborted;
  std::string bytes;
  std::string failure;
};

// Runs work() in a child process under limits. The child shares nothing back but the returned
// bytes (or an exception's what()), so work must not rely on side effects in this process.
SandboxResult RunSandboxed(const std::function<std::string()>& work,
                           const SandboxLimits& limits = {});

}  // namespace naowalk
