#include "naowalk/lcm_io/lcm_publisher.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

namespace naowalk::lcm_io {

LcmPublisher::LcmPublisher(const std::string& url)
    : url_(url), lcm_(std::make_unique<lcm::LCM>(url)) {
  if (!lcm_->good()) {
    throw InputError("LCM URL '" + url +
                     "' cannot be opened (udpm:// needs a multicast route, e.g. on lo)");
  }
}

LcmPublisher::~LcmPublisher() = default;

void LcmPublisher::Publish(std::string_view channel, std::int64_t /*utime: inside the message*/,
                           std::span<const std::uint8_t> data) {
  channel_.assign(channel);
  if (lcm_->publish(channel_, data.data(), static_cast<unsigned int>(data.size())) != 0) {
    throw std::runtime_error("LCM publish on " + channel_ + " to " + url_ + " failed");
  }
}

lcm::LCM& LcmPublisher::lcm() { return *lcm_; }

}  // namespace naowalk::lcm_io
