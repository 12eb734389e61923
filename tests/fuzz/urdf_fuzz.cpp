// libFuzzer harness: the URDF loader and its validation (model::ParseUrdfModel) on any bytes.
// Bad input must come out as InputError; anything else escaping, or a crash, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/model/urdf_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    naowalk::model::ParseUrdfModel(xml, "/nonexistent-fuzz-dir", "fuzz.urdf");
  } catch (const naowalk::InputError&) {
  }
  return 0;
}
