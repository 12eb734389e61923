#pragma once
// Numbered PNG frames in a directory (the --frames DIR output).

#include <string>

#include "naowalk/render/image.hpp"

namespace naowalk::render {

// Writes frames as DIR/frame_000000.png, frame_000001.png, ... in the order given.
class FrameDirWriter {
 public:
  // Creates dir (and its parents) when missing; InputError when it cannot or dir is a file.
  explicit FrameDirWriter(std::string dir);

  // Writes the next frame and returns its path; InputError when the file cannot be written.
  std::string Write(const Image& frame);

  // Number of frames written so far.
  int frames_written() const { return frames_written_; }

  // The directory.
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  int frames_written_ = 0;
};

}  // namespace naowalk::render
