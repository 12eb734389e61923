#include "naowalk/render/frame_dir_writer.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "naowalk/common/error.hpp"
#include "render_test_support.hpp"

using naowalk::render::Image;

TEST_CASE("FrameDirWriter numbers PNG frames in a directory it creates", "[render]") {
  const naowalk::testing::TempDir dir("frames");
  const std::string frames = dir.File("nested/frames");
  naowalk::render::FrameDirWriter writer(frames);
  CHECK(std::filesystem::is_directory(frames));
  for (int i = 0; i < 3; ++i) {
    Image frame(6, 4);
    frame.rgb[0] = static_cast<std::uint8_t>(100 + i);  // pixel (0, 0) red tells the frames apart
    const std::string path = writer.Write(frame);
    CHECK(path == frames + "/frame_00000" + std::to_string(i) + ".png");
  }
  CHECK(writer.frames_written() == 3);
  for (int i = 0; i < 3; ++i) {
    const Image decoded =
        naowalk::testing::ReadPng(frames + "/frame_00000" + std::to_string(i) + ".png");
    CHECK(decoded.width == 6);
    CHECK(decoded.height == 4);
    CHECK(decoded.Pixel(0, 0)[0] == 100 + i);
  }
  CHECK_FALSE(std::filesystem::exists(frames + "/frame_000003.png"));
}

TEST_CASE("FrameDirWriter rejects a directory path that is a file", "[render]") {
  const naowalk::testing::TempDir dir("frames");
  const std::string file = dir.File("plain-file");
  std::ofstream(file) << "x";
  REQUIRE_THROWS_WITH(naowalk::render::FrameDirWriter(file),
                      Catch::StartsWith("cannot create frames directory '" + file + "'"));
  REQUIRE_THROWS_AS(naowalk::render::FrameDirWriter(file + "/below"), naowalk::InputError);
}
