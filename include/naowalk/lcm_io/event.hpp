#pragma once
// One LCM event as naowalk records it: an encoded message on a channel at a simulated time.

#include <cstdint>
#include <string>
#include <vector>

namespace naowalk::lcm_io {

struct Event {
  std::string channel;             // LCM channel name, e.g. "NAOWALK_STATE"
  std::int64_t utime = 0;          // us of simulated time (the log event's timestamp)
  std::vector<std::uint8_t> data;  // the LCM-encoded message (fingerprint first)
};

}  // namespace naowalk::lcm_io
