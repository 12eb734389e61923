#include "naowalk/lcm_io/log_reader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <string>

#include "naowalk/lcm_io/log_file_publisher.hpp"
#include "naowalk/lcm_io/memory_publisher.hpp"
#include "naowalk/walk_params_t.hpp"
#include "sample_walk_log.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

using naowalk::lcm_io::LogError;
using naowalk::lcm_io::ReadLog;
using naowalk::lcm_io::TruncatedTail;
using naowalk::testing::FileBytes;
using naowalk::testing::TempDir;
using naowalk::testing::WriteBytes;

namespace {

constexpr int kCycles = 5;
constexpr std::size_t kEventHeaderBytes = 28;  // sync, eventnum, timestamp, two lengths

// Writes the sample walk to `path`; returns the byte offset where each event ends.
std::vector<std::size_t> WriteSampleLog(const std::string& path) {
  {
    naowalk::lcm_io::LogFilePublisher log(path);
    naowalk::testing::PublishSampleWalk(log, kCycles);
  }
  naowalk::lcm_io::MemoryPublisher memory;
  naowalk::testing::PublishSampleWalk(memory, kCycles);
  std::vector<std::size_t> ends;
  std::size_t end = 0;
  for (const auto& event : memory.events()) {
    end += kEventHeaderBytes + event.channel.size() + event.data.size();
    ends.push_back(end);
  }
  REQUIRE(FileBytes(path).size() == end);
  return ends;
}

}  // namespace

TEST_CASE("ReadLog lists the events per channel", "[lcm_io]") {
  TempDir dir("reader_channels");
  const std::string path = dir.File("walk.lcmlog");
  WriteSampleLog(path);
  const auto log = ReadLog(path);
  CHECK(log.path == path);
  CHECK(log.events.size() == 1 + naowalk::testing::kSampleMessagesPerCycle * kCycles);
  CHECK(log.truncated_bytes == 0);
  CHECK(log.Channels() == std::vector<std::string>{"NAOWALK_PARAMS", "NAOWALK_STABILITY",
                                                   "NAOWALK_STATE", "NAOWALK_TIMING",
                                                   "NAOWALK_TRUTH"});
  CHECK(log.OnChannel("NAOWALK_PARAMS").size() == 1);
  CHECK(log.OnChannel("NAOWALK_TIMING").size() == kCycles);
  CHECK(log.OnChannel("NO_SUCH_CHANNEL").empty());
}

TEST_CASE("A truncated log is an error naming the file, or its complete events on request",
          "[lcm_io]") {
  TempDir dir("reader_truncated");
  const std::string path = dir.File("walk.lcmlog");
  const std::vector<std::size_t> ends = WriteSampleLog(path);
  const auto whole = FileBytes(path);
  const std::size_t last_start = ends[ends.size() - 2];
  // Cut inside the sync word, inside the header, inside the channel name, inside the data.
  const std::size_t cut_at =
      GENERATE_COPY(last_start + 2, last_start + 20, last_start + 30, ends.back() - 1);
  WriteBytes(path, {whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut_at)});

  REQUIRE_THROWS_AS(ReadLog(path), LogError);
  REQUIRE_THROWS_WITH(ReadLog(path),
                      Catch::Contains(path) && Catch::Contains("truncated") &&
                          Catch::Contains(std::to_string(ends.size() - 1) + " complete events"));
  const auto log = ReadLog(path, TruncatedTail::kIgnore);
  CHECK(log.events.size() == ends.size() - 1);
  CHECK(log.truncated_bytes == static_cast<std::int64_t>(cut_at - last_start));
  CHECK(log.events.back().channel == "NAOWALK_TIMING");  // the cut event is NAOWALK_TRUTH
}

TEST_CASE("A file that is not an LCM log is a clear error", "[lcm_io]") {
  TempDir dir("reader_not_lcm");
  const std::string path = dir.File("notes.txt");
  const std::string text = GENERATE(std::string("time,margin\n0.00,0.031\n0.02,0.030\n"),
                                    std::string("ab"), std::string("\x89PNG\r\n\x1a\n...."));
  WriteBytes(path, {text.begin(), text.end()});
  REQUIRE_THROWS_AS(ReadLog(path), LogError);
  REQUIRE_THROWS_WITH(ReadLog(path), Catch::Contains(path) && Catch::Contains("not an LCM log"));
  REQUIRE_THROWS_WITH(ReadLog(path, TruncatedTail::kIgnore), Catch::Contains("not an LCM log"));
}

TEST_CASE("Bytes between or after events make the log corrupt", "[lcm_io]") {
  TempDir dir("reader_corrupt");
  const std::string path = dir.File("walk.lcmlog");
  const std::vector<std::size_t> ends = WriteSampleLog(path);
  auto bytes = FileBytes(path);
  const bool in_the_middle = GENERATE(true, false);
  const std::vector<unsigned char> junk = {'j', 'u', 'n', 'k', '!', '!'};
  bytes.insert(in_the_middle ? bytes.begin() + static_cast<std::ptrdiff_t>(ends[2]) : bytes.end(),
               junk.begin(), junk.end());
  WriteBytes(path, bytes);
  REQUIRE_THROWS_AS(ReadLog(path, TruncatedTail::kIgnore), LogError);
  REQUIRE_THROWS_WITH(ReadLog(path), Catch::Contains(path) && Catch::Contains("corrupt"));
}

TEST_CASE("A missing log names the file; an empty one has no events", "[lcm_io]") {
  TempDir dir("reader_missing");
  REQUIRE_THROWS_AS(ReadLog(dir.File("missing.lcmlog")), LogError);
  REQUIRE_THROWS_WITH(ReadLog(dir.File("missing.lcmlog")),
                      Catch::Contains("missing.lcmlog") && Catch::Contains("cannot open"));
  WriteBytes(dir.File("empty.lcmlog"), {});
  CHECK(ReadLog(dir.File("empty.lcmlog")).events.empty());
}

TEST_CASE("Decoding an event as the wrong type names channel and type", "[lcm_io]") {
  TempDir dir("reader_wrong_type");
  const std::string path = dir.File("walk.lcmlog");
  WriteSampleLog(path);
  const auto log = ReadLog(path);
  REQUIRE_THROWS_AS(naowalk::lcm_io::DecodeChannel<naowalk::stability_t>(log, "NAOWALK_STATE"),
                    LogError);
  REQUIRE_THROWS_WITH(
      naowalk::lcm_io::DecodeChannel<naowalk::stability_t>(log, "NAOWALK_STATE"),
      Catch::Contains("NAOWALK_STATE") && Catch::Contains("stability_t") && Catch::Contains(path));
  CHECK(naowalk::lcm_io::DecodeChannel<naowalk::walk_state_t>(log, "NAOWALK_STATE").size() ==
        kCycles);
}

TEST_CASE("A corrupt length inside an event is a decode error, not a crash (found by fuzzing)",
          "[lcm_io]") {
  naowalk::walk_state_t state{};
  state.num_joints = 1;
  state.joint_names = {"LHipYawPitch"};
  state.q_reference = {0.0};
  state.q_commanded = {0.0};
  state.q_measured = {0.0};
  naowalk::lcm_io::Event event;
  event.channel = "NAOWALK_STATE";
  event.data.resize(static_cast<std::size_t>(state.getEncodedSize()));
  REQUIRE(state.encode(event.data.data(), 0, static_cast<int>(event.data.size())) ==
          static_cast<int>(event.data.size()));
  // Fingerprint 8, utime 8, step 4, step_kind 1, phase 1, t_step 8, support_foot 1,
  // num_joints 4: then the first name's length, made negative (the generated decoder throws
  // std::length_error on it).
  const std::size_t length_at = 8 + 8 + 4 + 1 + 1 + 8 + 1 + 4;
  event.data[length_at] = 0x80;
  naowalk::lcm_io::LogContents log;
  log.path = "corrupt.lcmlog";
  log.events.push_back(event);
  REQUIRE_THROWS_WITH(naowalk::lcm_io::Decode<naowalk::walk_state_t>(log, log.events[0]),
                      Catch::Contains("corrupt.lcmlog") && Catch::Contains("walk_state_t"));
}

TEST_CASE("The count fields sit where count_fields.hpp says", "[lcm_io]") {
  const auto count_at = [](const std::vector<std::uint8_t>& data, std::size_t offset) {
    return (data[offset] << 24) | (data[offset + 1] << 16) | (data[offset + 2] << 8) |
           data[offset + 3];
  };
  naowalk::walk_state_t state{};
  state.num_joints = 3;
  state.joint_names = {"a", "b", "c"};
  state.q_reference = state.q_commanded = state.q_measured = {0.0, 0.0, 0.0};
  std::vector<std::uint8_t> data(static_cast<std::size_t>(state.getEncodedSize()));
  state.encode(data.data(), 0, static_cast<int>(data.size()));
  CHECK(count_at(data, naowalk::lcm_io::CountFields<naowalk::walk_state_t>::kFields[0].offset) ==
        3);
  naowalk::stability_t stability{};
  stability.num_aos_points = 5;
  stability.aos_S.assign(5, std::vector<double>(2, 0.0));
  data.assign(static_cast<std::size_t>(stability.getEncodedSize()), 0);
  stability.encode(data.data(), 0, static_cast<int>(data.size()));
  CHECK(count_at(data, naowalk::lcm_io::CountFields<naowalk::stability_t>::kFields[0].offset) == 5);
}

TEST_CASE("An array count larger than the event is refused before it is allocated (fuzzing)",
          "[lcm_io]") {
  naowalk::stability_t stability{};
  stability.num_aos_points = 1;
  stability.aos_S.assign(1, std::vector<double>(2, 0.0));
  naowalk::lcm_io::Event event;
  event.channel = "NAOWALK_STABILITY";
  event.data.resize(static_cast<std::size_t>(stability.getEncodedSize()));
  stability.encode(event.data.data(), 0, static_cast<int>(event.data.size()));
  const std::size_t at = naowalk::lcm_io::CountFields<naowalk::stability_t>::kFields[0].offset;
  // 2^27 points: 3.2 GB of vectors that this machine could allocate, for a 350-byte event.
  event.data[at] = 0x08;
  event.data[at + 1] = event.data[at + 2] = event.data[at + 3] = 0;
  naowalk::lcm_io::LogContents log;
  log.path = "huge.lcmlog";
  log.events.push_back(event);
  const long before = naowalk::testing::PeakResidentKb();
  REQUIRE_THROWS_WITH(naowalk::lcm_io::Decode<naowalk::stability_t>(log, log.events[0]),
                      Catch::Contains("huge.lcmlog") && Catch::Contains("stability_t"));
  CHECK(naowalk::testing::PeakResidentKb() - before <
        100 * 1024);  // refused before the generated decoder allocates
}

TEST_CASE("A string length below 1 is refused by the decoder (fuzzing)", "[lcm_io]") {
  naowalk::walk_params_t params{};
  params.ik_method = "lm-marker";
  naowalk::lcm_io::Event event;
  event.channel = "NAOWALK_PARAMS";
  event.data.resize(static_cast<std::size_t>(params.getEncodedSize()));
  params.encode(event.data.data(), 0, static_cast<int>(event.data.size()));
  const std::string marker = params.ik_method;
  const auto text = std::search(event.data.begin(), event.data.end(), marker.begin(), marker.end());
  REQUIRE(text != event.data.end());
  const std::size_t at = static_cast<std::size_t>(text - event.data.begin()) - 4;  // its length
  REQUIRE(event.data[at + 3] == marker.size() + 1);                                // and the NUL
  naowalk::lcm_io::LogContents log;
  log.path = "strings.lcmlog";
  log.events.push_back(event);
  REQUIRE(naowalk::lcm_io::Decode<naowalk::walk_params_t>(log, log.events[0]).ik_method == marker);
  // 0 took length - 1 = SIZE_MAX characters (std::length_error); INT_MIN and -1 overflowed into
  // reads far past the event.
  for (const std::uint32_t length : {0x00000000u, 0x80000000u, 0xffffffffu}) {
    CAPTURE(length);
    for (int b = 0; b < 4; ++b) {
      log.events[0].data[at + static_cast<std::size_t>(b)] =
          static_cast<std::uint8_t>(length >> (24 - 8 * b));
    }
    REQUIRE_THROWS_WITH(naowalk::lcm_io::Decode<naowalk::walk_params_t>(log, log.events[0]),
                        Catch::Contains("strings.lcmlog") && Catch::Contains("walk_params_t"));
  }
}
