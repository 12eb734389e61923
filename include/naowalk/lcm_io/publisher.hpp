#pragma once
// Where the walk's LCM messages go: a log file, a live LCM URL, memory, or several of these.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "naowalk/common/error.hpp"

namespace naowalk::lcm_io {

// Receives encoded LCM messages. Implementations: LogFilePublisher, LcmPublisher,
// MemoryPublisher, FanOutPublisher.
class Publisher {
 public:
  virtual ~Publisher() = default;

  // Sends one encoded message (`data`, as produced by an lcm-gen type's encode()) on `channel`,
  // stamped with `utime`, us of simulated time. Throws std::runtime_error when the message
  // cannot be delivered (a write to the log failed, LCM refused it).
  virtual void Publish(std::string_view channel, std::int64_t utime,
                       std::span<const std::uint8_t> data) = 0;
};

// Encodes `msg` (any lcm-gen C++ type whose first field is int64_t utime) and publishes it on
// `channel` at msg.utime. The encode buffer is reused per message type and thread: no heap
// allocation once it has grown to the largest message.
template <class Msg>
void Publish(Publisher& out, std::string_view channel, const Msg& msg) {
  thread_local std::vector<std::uint8_t> buffer;
  const int size = msg.getEncodedSize();
  buffer.resize(static_cast<std::size_t>(size));
  const int written = msg.encode(buffer.data(), 0, size);
  NAOWALK_INVARIANT(written == size, "an LCM message encodes to its getEncodedSize()");
  out.Publish(channel, msg.utime, std::span<const std::uint8_t>(buffer.data(), buffer.size()));
}

}  // namespace naowalk::lcm_io
