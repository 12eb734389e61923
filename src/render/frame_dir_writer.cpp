#include "naowalk/render/frame_dir_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "naowalk/common/error.hpp"
#include "naowalk/render/png_writer.hpp"

namespace naowalk::render {

FrameDirWriter::FrameDirWriter(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError("frames directory must not be empty");
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error || !std::filesystem::is_directory(dir_)) {
    throw InputError("cannot create frames directory '" + dir_ + "': " +
                     (error ? error.message() : std::string("it exists and is not a directory")));
  }
}

std::string FrameDirWriter::Write(const Image& frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png", frames_written_);
  const std::string path = (std::filesystem::path(dir_) / name).string();
  WritePng(frame, path);
  ++frames_written_;
  return path;
}

}  // namespace naowalk::render
