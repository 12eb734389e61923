#include "naowalk/common/sandbox.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <sstream>

// The sanitizers' runtime, where the build links one (weak: null otherwise).
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace naowalk {

namespace {

// The child's exit codes besides 0 (the work's bytes follow) and 1 (its exception's what()).
constexpr int kChildThrewUnknown = 3;
constexpr int kChildDied = 4;  // a sanitizer's report (crash or allocation failure)
constexpr int kChildOutOfMemory = 5;

// The child's address space now, bytes (VmSize): the cap is counted from it, because a
// sanitizer build has terabytes reserved for its shadow memory before the work starts.
std::size_t AddressSpaceBytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  }
  return 0;
}

bool WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void ChildDied() { _exit(kChildDied); }

[[noreturn]] void RunChild(const std::function<std::string()>& work, const SandboxLimits& limits,
                           int out) {
  // A sanitizer's report in the child ends the child only (a fuzzer's own death callback would
  // record the input as its crash, although naowalk contains it).
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(ChildDied);
  const rlim_t cap = static_cast<rlim_t>(AddressSpaceBytes() + limits.memory_bytes);
  const rlimit address_space{cap, cap};
  setrlimit(RLIMIT_AS, &address_space);
  int code = 0;
  std::string bytes;
  try {
    bytes = work();
  } catch (const std::bad_alloc&) {
    _exit(kChildOutOfMemory);
  } catch (const std::exception& e) {
    code = 1;
    bytes = e.what();
  } catch (...) {
    _exit(kChildThrewUnknown);
  }
  _exit(WriteAll(out, bytes.data(), bytes.size()) ? code : kChildDied);
}

}  // namespace

SandboxResult RunSandboxed(const std::function<std::string()>& work, const SandboxLimits& limits) {
  SandboxResult result;
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) {
    result.failure = std::string("cannot create a pipe: ") + std::strerror(errno);
    return result;
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t child = fork();
  if (child < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    result.failure = std::string("cannot fork: ") + std::strerror(errno);
    return result;
  }
  if (child == 0) {
    close(pipe_fds[0]);
    RunChild(work, limits, pipe_fds[1]);
  }
  close(pipe_fds[1]);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits.timeout_s));
  bool timed_out = false;
  char buffer[65536];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd readable{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&readable, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline is checked at the top
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: it has finished
    result.bytes.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  if (timed_out) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    std::ostringstream text;
    text << "took longer than " << limits.timeout_s << " s";
    result.failure = text.str();
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result.outcome = SandboxOutcome::kReturned;
    return result;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
    result.outcome = SandboxOutcome::kThrew;
    result.failure = result.bytes;
  } else if (WIFSIGNALED(status)) {
    result.failure = std::string("crashed (") + strsignal(WTERMSIG(status)) + ")";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kChildOutOfMemory) {
    result.failure = "ran out of memory (" + std::to_string(limits.memory_bytes >> 20) + " MiB)";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kChildThrewUnknown) {
    result.failure = "threw an unknown exception";
  } else {
    result.failure = "crashed or ran out of memory";
  }
  result.bytes.clear();
  return result;
}

}  // namespace naowalk
