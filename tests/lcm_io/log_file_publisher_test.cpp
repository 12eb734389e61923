#include "naowalk/lcm_io/log_file_publisher.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>

#include "naowalk/lcm_io/log_reader.hpp"
#include "naowalk/lcm_io/memory_publisher.hpp"
#include "sample_walk_log.hpp"
#include "temp_dir.hpp"

using naowalk::lcm_io::LogFilePublisher;
using naowalk::lcm_io::MemoryPublisher;
using naowalk::lcm_io::ReadLog;
using naowalk::testing::FileBytes;
using naowalk::testing::PublishSampleWalk;
using naowalk::testing::TempDir;

namespace {

// The sample walk as a list of events (what the log must hold).
std::vector<naowalk::lcm_io::Event> SampleEvents(int cycles, std::uint64_t seed = 7) {
  MemoryPublisher memory;
  PublishSampleWalk(memory, cycles, seed);
  return memory.events();
}

void CheckSameEvents(const std::vector<naowalk::lcm_io::Event>& got,
                     const std::vector<naowalk::lcm_io::Event>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    CHECK(got[i].channel == want[i].channel);
    CHECK(got[i].utime == want[i].utime);
    CHECK(got[i].data == want[i].data);
  }
}

}  // namespace

TEST_CASE("A log decodes with the generated types; timestamps are the simulated utimes",
          "[lcm_io]") {
  TempDir dir("log_decode");
  const int cycles = 25;
  {
    LogFilePublisher log(dir.File("walk.lcmlog"));
    PublishSampleWalk(log, cycles);
    CHECK(log.event_count() == 1 + naowalk::testing::kSampleMessagesPerCycle * cycles);
  }
  const auto contents = ReadLog(dir.File("walk.lcmlog"));
  CheckSameEvents(contents.events, SampleEvents(cycles));

  using namespace naowalk::lcm_io;
  const auto params = DecodeChannel<naowalk::walk_params_t>(contents, kParamsChannel);
  const auto states = DecodeChannel<naowalk::walk_state_t>(contents, kStateChannel);
  const auto stabilities = DecodeChannel<naowalk::stability_t>(contents, kStabilityChannel);
  const auto timings = DecodeChannel<naowalk::controller_timing_t>(contents, kTimingChannel);
  const auto truths = DecodeChannel<naowalk::sim_truth_t>(contents, kTruthChannel);
  REQUIRE(params.size() == 1);
  REQUIRE(truths.size() == cycles);
  REQUIRE(states.size() == cycles);
  REQUIRE(stabilities.size() == cycles);
  REQUIRE(timings.size() == cycles);
  const auto state_events = contents.OnChannel(kStateChannel);
  for (int k = 0; k < cycles; ++k) {
    CHECK(states[k].utime == k * naowalk::testing::kSampleCycleUs);
    CHECK(state_events[k]->utime == states[k].utime);  // event timestamp == simulated time
    CHECK(stabilities[k].utime == states[k].utime);
    CHECK(timings[k].utime == states[k].utime);
    CHECK(truths[k].utime == states[k].utime);
  }
  CHECK(states[3].joint_names.at(0) == "LHipYawPitch");
  CHECK(params[0].urdf == "urdf/nao.urdf");
}

TEST_CASE("LCM's own reader (lcm::LogFile) reads the same events back", "[lcm_io]") {
  TempDir dir("log_lcm_reader");
  {
    LogFilePublisher log(dir.File("walk.lcmlog"));
    PublishSampleWalk(log, 8);
  }
  const auto want = SampleEvents(8);
  lcm::LogFile file(dir.File("walk.lcmlog"), "r");
  REQUIRE(file.good());
  std::size_t count = 0;
  while (const lcm::LogEvent* event = file.readNextEvent()) {
    REQUIRE(count < want.size());
    CHECK(event->eventnum == static_cast<std::int64_t>(count));
    CHECK(event->timestamp == want[count].utime);
    CHECK(event->channel == want[count].channel);
    const auto* data = static_cast<const std::uint8_t*>(event->data);
    CHECK(std::vector<std::uint8_t>(data, data + event->datalen) == want[count].data);
    ++count;
  }
  CHECK(count == want.size());
}

TEST_CASE("Two identical runs write byte-identical logs", "[lcm_io]") {
  TempDir dir("log_identical");
  for (const char* name : {"a.lcmlog", "b.lcmlog"}) {
    LogFilePublisher log(dir.File(name));
    PublishSampleWalk(log, 40);
  }
  {
    LogFilePublisher log(dir.File("other_seed.lcmlog"));
    PublishSampleWalk(log, 40, /*seed=*/8);
  }
  const auto a = FileBytes(dir.File("a.lcmlog"));
  CHECK(a.size() > 40 * naowalk::testing::kSampleMessagesPerCycle * 100);
  CHECK(a == FileBytes(dir.File("b.lcmlog")));
  CHECK(a != FileBytes(dir.File("other_seed.lcmlog")));  // the comparison can fail
}

TEST_CASE("A log is complete and readable while its writer is still open", "[lcm_io]") {
  TempDir dir("log_open");
  LogFilePublisher log(dir.File("walk.lcmlog"));
  PublishSampleWalk(log, 10);
  CheckSameEvents(ReadLog(dir.File("walk.lcmlog")).events, SampleEvents(10));
}

TEST_CASE("A writer killed by a signal leaves every event it published", "[lcm_io]") {
  const int signal_number = GENERATE(SIGKILL, SIGINT, SIGABRT);
  TempDir dir("log_killed");
  const std::string path = dir.File("walk.lcmlog");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // No destructor, no close, no stdio flush at exit: only what Publish already wrote survives.
    try {
      LogFilePublisher log(path);
      PublishSampleWalk(log, 30);
      std::signal(signal_number, SIG_DFL);
      std::raise(signal_number);
    } catch (...) {
    }
    ::_exit(99);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == signal_number);
  CheckSameEvents(ReadLog(path).events, SampleEvents(30));
}

TEST_CASE("LogFilePublisher creates missing parent folders", "[lcm_io]") {
  TempDir dir("log_parents");
  const std::string path = dir.File("out/run1/walk.lcmlog");
  LogFilePublisher log(path);
  CHECK(log.path() == path);
  CHECK(std::filesystem::exists(path));
}

TEST_CASE("LogFilePublisher names a path it cannot open", "[lcm_io]") {
  TempDir dir("log_bad_path");
  naowalk::testing::WriteBytes(dir.File("a_file"), {1});
  const std::string path = dir.File("a_file/walk.lcmlog");  // a folder that is a file
  REQUIRE_THROWS_AS(LogFilePublisher(path), naowalk::InputError);
  REQUIRE_THROWS_WITH(LogFilePublisher(path), Catch::Contains(path));
}

TEST_CASE("LogFilePublisher rejects an event earlier than the previous one", "[lcm_io]") {
  TempDir dir("log_time_order");
  LogFilePublisher log(dir.File("walk.lcmlog"));
  const std::vector<std::uint8_t> data = {1, 2};
  log.Publish("X", 1000, data);
  log.Publish("Y", 1000, data);  // same time: several channels per cycle
  REQUIRE_THROWS_AS(log.Publish("X", 999, data), naowalk::InputError);
  CHECK(log.event_count() == 2);
  CHECK(ReadLog(dir.File("walk.lcmlog")).events.size() == 2);
}
