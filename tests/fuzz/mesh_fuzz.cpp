// libFuzzer harness: the mesh loader (model::LoadMesh, assimp) on any bytes. The first byte picks
// the file type the bytes are written as (STL, OBJ, Collada, and PLY, which the loader refuses),
// the rest is the file. Bad input must come out as InputError; anything else escaping, a crash or
// a hang is a finding.
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "naowalk/common/error.hpp"
#include "naowalk/model/mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::array<const char*, 4> kExtensions = {".stl", ".obj", ".dae", ".ply"};
  const std::string path = "/tmp/naowalk-fuzz-mesh-" + std::to_string(getpid()) +
                           kExtensions[data[0] % kExtensions.size()];
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    naowalk::model::LoadMesh(path);
  } catch (const naowalk::InputError&) {
  }
  unlink(path.c_str());
  return 0;
}
