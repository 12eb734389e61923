#pragma once
// Reads an LCM event log back (the lcm-logger / lcm::LogFile format, parsed strictly) and decodes
// its events with the generated types.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "naowalk/lcm_io/count_fields.hpp"
#include "naowalk/lcm_io/event.hpp"

namespace naowalk::lcm_io {

// A file that cannot be read as an LCM log: missing, not an LCM log, truncated, corrupt, or an
// event that does not decode as the expected type. what() is one line naming the file.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What to do with bytes after the last complete event (a writer killed in the middle of one).
enum class TruncatedTail {
  kError,   // throw LogError: the file is truncated
  kIgnore,  // keep the complete events; LogContents::truncated_bytes says how much was dropped
};

// All events of a log, in file order.
struct LogContents {
  std::string path;
  std::vector<Event> events;         // utime = the event's timestamp
  std::int64_t truncated_bytes = 0;  // bytes after the last complete event (kIgnore only)

  // The events of one channel, in file order (empty when the channel is absent).
  std::vector<const Event*> OnChannel(std::string_view channel) const;

  // The channels present, sorted.
  std::vector<std::string> Channels() const;
};

// Reads every event of the LCM log at `path`; the event's timestamp becomes Event::utime.
// Throws LogError when the file cannot be opened, does not start with an LCM event header
// ("not an LCM log"), has bytes that are not an event ("corrupt"), or (with TruncatedTail::kError)
// ends inside an event ("truncated"). An empty file is a log with no events.
LogContents ReadLog(const std::string& path, TruncatedTail tail = TruncatedTail::kError);

// Decodes one event as Msg (an lcm-gen C++ type). Throws LogError naming the log, the channel and
// the type when the fingerprint or the size does not match, when an array count is negative or
// larger than the event's bytes allow (count_fields.hpp), or when a string length is below 1 or
// larger than the bytes left.
template <class Msg>
Msg Decode(const LogContents& log, const Event& event) {
  Msg msg;
  const int size = static_cast<int>(event.data.size());
  int decoded = -1;
  // A count that more elements than the event has bytes for would take: corrupt, refused before
  // the generated decoder allocates for it.
  bool counts_fit = true;
  for (const CountField& field : CountFields<Msg>::kFields) {
    if (field.offset + 4 > event.data.size()) continue;  // too short: the decoder says so
    const std::uint8_t* p = &event.data[field.offset];
    const std::int32_t count =
        static_cast<std::int32_t>((std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                                  (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]});
    counts_fit = counts_fit && count >= 0 &&
                 static_cast<std::size_t>(count) <= event.data.size() / field.element_bytes;
  }
  // A string length below 1 is refused by the decoders themselves (harden_decoders.cmake).
  if (counts_fit) decoded = msg.decode(event.data.data(), 0, size);
  if (decoded != size) {
    throw LogError(log.path + ": an event on " + event.channel + " at utime " +
                   std::to_string(event.utime) + " does not decode as " + Msg::getTypeName());
  }
  return msg;
}

// Decodes every event of `channel` as Msg, in file order (see Decode).
template <class Msg>
std::vector<Msg> DecodeChannel(const LogContents& log, std::string_view channel) {
  std::vector<Msg> messages;
  for (const Event* event : log.OnChannel(channel)) messages.push_back(Decode<Msg>(log, *event));
  return messages;
}

}  // namespace naowalk::lcm_io
