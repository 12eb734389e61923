#include "naowalk/lcm_io/log_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

namespace naowalk::lcm_io {
namespace {

// The LCM log format (lcm-logger, lcm::LogFile): each event is the sync word, eventnum (int64),
// timestamp (int64), channel length (int32), data length (int32), channel, data; big-endian.
constexpr std::array<std::uint8_t, 4> kSyncWord = {0xED, 0xA1, 0xDA, 0x01};
constexpr std::size_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;

std::uint64_t BigEndian(const std::uint8_t* bytes, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

// True when the `count` bytes at `bytes` are the start of the sync word.
bool StartsWithSync(const std::uint8_t* bytes, std::size_t count) {
  return std::equal(bytes, bytes + std::min(count, kSyncWord.size()), kSyncWord.begin());
}

std::vector<std::uint8_t> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LogError("cannot open log " + path + ": " + std::strerror(errno));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::vector<const Event*> LogContents::OnChannel(std::string_view channel) const {
  std::vector<const Event*> selected;
  for (const Event& event : events) {
    if (event.channel == channel) selected.push_back(&event);
  }
  return selected;
}

std::vector<std::string> LogContents::Channels() const {
  std::set<std::string> names;
  for (const Event& event : events) names.insert(event.channel);
  return {names.begin(), names.end()};
}

LogContents ReadLog(const std::string& path, TruncatedTail tail) {
  const std::vector<std::uint8_t> bytes = ReadFile(path);
  LogContents log;
  log.path = path;
  std::size_t offset = 0;
  const auto corrupt = [&](const std::string& what) {
    return LogError(path + " is corrupt: " + what + " at byte " + std::to_string(offset) +
                    " after " + std::to_string(log.events.size()) + " events");
  };
  while (offset < bytes.size()) {
    const std::uint8_t* event = bytes.data() + offset;
    const std::size_t remaining = bytes.size() - offset;
    const bool synced = StartsWithSync(event, remaining);
    if (!synced && offset == 0) {
      throw LogError(path + " is not an LCM log (it does not start with an LCM event header)");
    }
    if (!synced) throw corrupt("no LCM event header");
    bool cut = remaining < kHeaderBytes;
    if (!cut) {
      const auto channel_bytes = static_cast<std::int32_t>(BigEndian(event + 20, 4));
      const auto data_bytes = static_cast<std::int32_t>(BigEndian(event + 24, 4));
      if (channel_bytes <= 0 || data_bytes < 0) throw corrupt("an event with a negative length");
      const std::size_t size = kHeaderBytes + static_cast<std::size_t>(channel_bytes) +
                               static_cast<std::size_t>(data_bytes);
      cut = size > remaining;
      if (!cut) {
        const auto* channel = reinterpret_cast<const char*>(event + kHeaderBytes);
        const std::uint8_t* data = event + kHeaderBytes + channel_bytes;
        log.events.push_back(Event{std::string(channel, static_cast<std::size_t>(channel_bytes)),
                                   static_cast<std::int64_t>(BigEndian(event + 12, 8)),
                                   {data, data + data_bytes}});
        offset += size;
      }
    }
    if (cut) {
      if (tail == TruncatedTail::kError) {
        throw LogError(path + " is truncated: it ends inside an event, " +
                       std::to_string(remaining) + " bytes after its " +
                       std::to_string(log.events.size()) + " complete events");
      }
      log.truncated_bytes = static_cast<std::int64_t>(remaining);
      break;
    }
  }
  return log;
}

}  // namespace naowalk::lcm_io
