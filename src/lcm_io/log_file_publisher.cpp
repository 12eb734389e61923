#include "naowalk/lcm_io/log_file_publisher.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <system_error>

namespace naowalk::lcm_io {

LogFilePublisher::LogFilePublisher(const std::string& path)
    : path_(path), event_(std::make_unique<lcm::LogEvent>()) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ignored;  // a failure shows when the file is opened below
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  errno = 0;
  log_ = std::make_unique<lcm::LogFile>(path, "w");
  if (!log_->good()) {
    const int error = errno;
    throw InputError("log file " + path + " cannot be opened for writing" +
                     (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
  }
}

LogFilePublisher::~LogFilePublisher() = default;

void LogFilePublisher::Publish(std::string_view channel, std::int64_t utime,
                               std::span<const std::uint8_t> data) {
  if (event_count_ > 0 && utime < last_utime_) {
    throw InputError("utime must be >= the previous event's utime " + std::to_string(last_utime_) +
                     " in log " + path_ + ", got " + std::to_string(utime));
  }
  lcm::LogEvent& event = *event_;
  event.eventnum = event_count_;
  event.timestamp = utime;  // simulated time: reruns are byte-identical, replay is at sim speed
  event.channel.assign(channel);
  event.datalen = static_cast<std::int32_t>(data.size());
  // lcm_eventlog_write_event only reads the buffer; the C API is not const-correct.
  event.data = const_cast<std::uint8_t*>(data.data());
  if (log_->writeEvent(&event) != 0 || std::fflush(log_->getFilePtr()) != 0) {
    throw std::runtime_error("writing an event on " + std::string(channel) + " to log " + path_ +
                             " failed: " + std::strerror(errno));
  }
  ++event_count_;
  last_utime_ = utime;
}

}  // namespace naowalk::lcm_io
