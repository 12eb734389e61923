#pragma once
// Publishes every message live through LCM (lcm::LCM), e.g. to lcm-spy or lcm-logger.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "naowalk/lcm_io/publisher.hpp"

namespace lcm {
class LCM;
}  // namespace lcm

namespace naowalk::lcm_io {

// Publishes on an LCM URL: "udpm://239.255.76.67:7667?ttl=0" (multicast on this machine),
// "memq://" (in-process queue, for tests). The utime is carried inside the message only; LCM
// stamps received events with the receiver's clock.
class LcmPublisher final : public Publisher {
 public:
  // Opens `url`. Throws InputError naming the URL when LCM cannot open it.
  explicit LcmPublisher(const std::string& url);
  ~LcmPublisher() override;
  LcmPublisher(const LcmPublisher&) = delete;
  LcmPublisher& operator=(const LcmPublisher&) = delete;

  // Publishes `data` on `channel`; std::runtime_error when LCM refuses it.
  void Publish(std::string_view channel, std::int64_t utime,
               std::span<const std::uint8_t> data) override;

  // The LCM instance, to subscribe and handle in the same process (memq:// has no other reader).
  lcm::LCM& lcm();

  // The URL as given.
  const std::string& url() const { return url_; }

 private:
  std::string url_;
  std::string channel_;  // reused: lcm::LCM::publish takes a std::string
  std::unique_ptr<lcm::LCM> lcm_;
};

}  // namespace naowalk::lcm_io
