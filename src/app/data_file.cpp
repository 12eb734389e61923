#include "data_file.hpp"

#include <filesystem>
#include <system_error>

namespace naowalk::app {

std::string DataFile(const std::string& relative) {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return relative;
  const std::filesystem::path folder = exe.parent_path();
  // NAOWALK_DATA_FROM_BIN: the data folder relative to the executable's (src/app/CMakeLists.txt).
  for (const std::filesystem::path& base : {folder, folder / NAOWALK_DATA_FROM_BIN}) {
    const std::filesystem::path candidate = base / relative;
    if (std::filesystem::is_regular_file(candidate, error)) {
      return candidate.lexically_normal().string();
    }
  }
  return relative;
}

}  // namespace naowalk::app
