#pragma once
// Writes every message to an LCM event log (lcm::LogFile), stamped with simulated time.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "naowalk/lcm_io/publisher.hpp"

namespace lcm {
class LogFile;
struct LogEvent;
}  // namespace lcm

namespace naowalk::lcm_io {

// An LCM log file (the format of lcm-logger, read by lcm-logplayer, lcm-spy and lcm.EventLog).
// Each event's timestamp is the message's simulated utime, not the wall clock, so two runs of
// the same walk give byte-identical files and lcm-logplayer replays at simulated speed.
// Every event is flushed to the operating system as it is written: after a crash, a fall or
// SIGINT the file holds every event published before it.
class LogFilePublisher final : public Publisher {
 public:
  // Creates (or truncates) the log at `path`, creating missing parent folders.
  // Throws InputError naming the path when it cannot be opened for writing.
  explicit LogFilePublisher(const std::string& path);
  ~LogFilePublisher() override;
  LogFilePublisher(const LogFilePublisher&) = delete;
  LogFilePublisher& operator=(const LogFilePublisher&) = delete;

  // Appends one event with timestamp = utime and flushes it. utime must not be smaller than the
  // previous event's (InputError otherwise); std::runtime_error when the write fails.
  void Publish(std::string_view channel, std::int64_t utime,
               std::span<const std::uint8_t> data) override;

  // The log's path as given.
  const std::string& path() const { return path_; }

  // Events written so far.
  std::int64_t event_count() const { return event_count_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  std::unique_ptr<lcm::LogEvent> event_;  // reused: no allocation per event once grown
  std::int64_t event_count_ = 0;
  std::int64_t last_utime_ = 0;
};

}  // namespace naowalk::lcm_io
