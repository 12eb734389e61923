// libFuzzer harness: what `naowalk render --log` reads of a log, on any bytes: the LCM log reader
// (lcm_io::ReadLog, a truncated tail ignored), the decoding of the walk's channels, and the walk
// plan from the logged parameters. Bad input must come out as LogError or InputError; anything
// else escaping, or a crash, is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/log_reader.hpp"
#include "naowalk/lcm_io/walk_params_message.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_params_t.hpp"
#include "naowalk/walk_state_t.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace naowalk;
  const std::string path = "/tmp/naowalk-fuzz-log-" + std::to_string(getpid()) + ".lcmlog";
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const lcm_io::LogContents log = lcm_io::ReadLog(path, lcm_io::TruncatedTail::kIgnore);
    lcm_io::DecodeChannel<walk_state_t>(log, lcm_io::kStateChannel);
    lcm_io::DecodeChannel<stability_t>(log, lcm_io::kStabilityChannel);
    for (const walk_params_t& params :
         lcm_io::DecodeChannel<walk_params_t>(log, lcm_io::kParamsChannel)) {
      const lipm::WalkPlan plan(lcm_io::WalkParamsOf(params));
    }
  } catch (const lcm_io::LogError&) {
  } catch (const InputError&) {
  }
  unlink(path.c_str());
  return 0;
}
