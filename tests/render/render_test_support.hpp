#pragma once
// Helpers of the render tests: a temporary directory, reading PNG files back, running a command.

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "naowalk/render/image.hpp"

namespace naowalk::testing {

// A fresh directory under the system temporary directory, removed with its contents at scope end.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("naowalk-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // path / name as a string.
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Decodes a PNG file with libpng into an RGB8 image; throws std::runtime_error when it cannot.
inline render::Image ReadPng(const std::string& path) {
  png_image header;
  std::memset(&header, 0, sizeof(header));
  header.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&header, path.c_str()) == 0) {
    throw std::runtime_error("cannot read PNG " + path + ": " + header.message);
  }
  header.format = PNG_FORMAT_RGB;
  render::Image image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (png_image_finish_read(&header, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    throw std::runtime_error("cannot decode PNG " + path + ": " + header.message);
  }
  return image;
}

// Standard output of a shell command (throws std::runtime_error if it cannot run or fails).
inline std::string RunCommand(const std::string& command) {
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  std::string output;
  char chunk[65536];
  for (std::size_t n = 0; (n = std::fread(chunk, 1, sizeof(chunk), pipe)) > 0;)
    output.append(chunk, n);
  if (::pclose(pipe) != 0) throw std::runtime_error("command failed: " + command);
  return output;
}

}  // namespace naowalk::testing
