#include "naowalk/render/background_walk_video.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "nao_scene_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/render/render_error.hpp"
#include "naowalk/render/walk_video.hpp"
#include "render_test_support.hpp"

using naowalk::Foot;
using naowalk::Iso3;
using naowalk::Vec2;
using naowalk::Vec3;
using naowalk::render::BackgroundWalkVideo;
using naowalk::render::PlannedFootprint;
using naowalk::render::WalkFrame;
using naowalk::render::WalkVideo;
using naowalk::render::WalkVideoOptions;

namespace {

constexpr double kCycle = 0.02;  // s, the 50 Hz stream

// A walk-like stream whose buffers the caller reuses from frame to frame, as the walk's frame
// builder does: the torso slides, the footprints move and the support area changes each frame.
class ReusedBuffers {
 public:
  ReusedBuffers() : model_(naowalk::testing::LoadNao()), footprints_(2) {}

  // Overwrites the buffers with frame i and returns it (a view of them).
  const WalkFrame& Frame(int i) {
    const double x = 0.004 * i;
    X_W_links_ = naowalk::testing::StandingLinkPoses(model_, 0.31 - 0.001 * (i % 5), x, 0.0);
    footprints_[0] = {Foot::kLeft, Iso3::Identity()};
    footprints_[1] = {Foot::kRight, Iso3::Identity()};
    footprints_[0].X_W_sole.translation() = Vec3(x + 0.01 * (i % 3), 0.05, 0.0);
    footprints_[1].X_W_sole.translation() = Vec3(x, -0.05, 0.0);
    frame_ = WalkFrame{};
    frame_.t = 1.0 + i * kCycle;
    frame_.step = i / 10;
    frame_.step_count = 8;
    frame_.support = i % 20 < 10 ? Foot::kLeft : Foot::kRight;
    frame_.p_W_torso = Vec3(x, 0.0, 0.31);
    frame_.footprints = footprints_;
    naowalk::render::FrameStability stability;
    stability.X_W_S = footprints_[0].X_W_sole;
    stability.aos_S = {{-0.05, -0.03}, {0.1, -0.03}, {0.1, 0.03 + 0.002 * (i % 7)}, {-0.05, 0.03}};
    stability.cop_S = Vec2(0.001 * (i % 11), 0.0);
    stability.margin = 0.02;
    if (i % 4 != 0) frame_.stability = stability;
    return frame_;
  }

  const std::vector<Iso3>& LinkPoses() const { return X_W_links_; }
  const naowalk::model::UrdfModel& model() const { return model_; }

 private:
  naowalk::model::UrdfModel model_;
  std::vector<Iso3> X_W_links_;
  std::vector<PlannedFootprint> footprints_;
  WalkFrame frame_;
};

WalkVideoOptions SmallFrames(const std::string& dir) {
  WalkVideoOptions options;
  options.frames_dir = dir;
  options.width = 96;
  options.height = 72;
  options.fps = 25.0;
  return options;
}

std::vector<std::string> FileNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string Bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string ProbeFrames(const std::string& video) {
  return naowalk::testing::RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of default=noprint_wrappers=1 '" +
      video + "'");
}

}  // namespace

TEST_CASE(
    "BackgroundWalkVideo writes the PNG files WalkVideo writes, though the caller reuses "
    "its buffers",
    "[render]") {
  const naowalk::testing::TempDir dir("background-video-png");
  ReusedBuffers stream;
  // One after the other: the walk draws with one renderer at a time.
  std::vector<int> direct_due;
  {
    WalkVideo direct(SmallFrames(dir.File("direct")));
    for (int i = 0; i < 40; ++i) {
      const WalkFrame& frame = stream.Frame(i);
      direct_due.push_back(direct.FramesDue(frame.t));
      direct.AddFrame(stream.model(), stream.LinkPoses(), frame);
    }
    direct.Close();
  }
  {
    BackgroundWalkVideo background(SmallFrames(dir.File("background")), 2);
    for (int i = 0; i < 40; ++i) {
      const WalkFrame& frame = stream.Frame(i);
      CHECK(background.FramesDue(frame.t) == direct_due[static_cast<size_t>(i)]);
      background.AddFrame(stream.model(), stream.LinkPoses(), frame);
    }
    background.Close();
  }
  const std::vector<std::string> names = FileNames(dir.File("direct"));
  REQUIRE(names.size() == 20);  // 0.8 s at 25 fps
  REQUIRE(FileNames(dir.File("background")) == names);
  for (const std::string& name : names) {
    CAPTURE(name);
    CHECK(Bytes(dir.File("background/" + name)) == Bytes(dir.File("direct/" + name)));
  }
}

TEST_CASE("A stream cut short (a fall) and left to the destructor is a complete video",
          "[render]") {
  const naowalk::testing::TempDir dir("background-video-cut");
  ReusedBuffers stream;
  WalkVideoOptions options;
  options.video_path = dir.File("walk.mp4");
  options.width = 160;
  options.height = 120;
  options.fps = 25.0;
  {
    BackgroundWalkVideo video(options, 1);
    for (int i = 0; i < 25; ++i)
      video.AddFrame(stream.model(), stream.LinkPoses(), stream.Frame(i));
  }  // no Close: the queue is drawn and ffmpeg finished here
  CHECK_THAT(ProbeFrames(options.video_path), Catch::Contains("nb_read_frames=13\n"));
}

TEST_CASE("BackgroundWalkVideo reports bad frames at once and the worker's failures later",
          "[render]") {
  const naowalk::testing::TempDir dir("background-video-errors");
  ReusedBuffers stream;
  WalkVideoOptions options = SmallFrames(dir.File("frames"));
  options.fps = 0.0;
  CHECK_THROWS_AS(BackgroundWalkVideo(options), naowalk::InputError);
  options.fps = 25.0;
  options.video_path = dir.File("walk.mp4");
  options.ffmpeg = dir.File("no-such-ffmpeg");
  CHECK_THROWS_AS(BackgroundWalkVideo(options), naowalk::render::RenderError);

  options.video_path.clear();
  BackgroundWalkVideo video(options);
  video.AddFrame(stream.model(), stream.LinkPoses(), stream.Frame(5));
  CHECK_THROWS_WITH(video.AddFrame(stream.model(), stream.LinkPoses(), stream.Frame(4)),
                    Catch::Contains("walk frame time"));
  const std::vector<Iso3> too_few(3, Iso3::Identity());
  CHECK_THROWS_WITH(video.AddFrame(stream.model(), too_few, stream.Frame(6)),
                    Catch::Contains("robot link pose count"));
  video.Close();
  CHECK_THROWS_AS(video.AddFrame(stream.model(), stream.LinkPoses(), stream.Frame(7)),
                  naowalk::InputError);

  // ffmpeg that exits at once: the failure reaches the caller by Close at the latest.
  WalkVideoOptions failing = options;
  failing.video_path = dir.File("fails.mp4");
  failing.frames_dir.clear();
  failing.ffmpeg = "false";
  BackgroundWalkVideo broken(failing);
  REQUIRE_THROWS_WITH(
      [&] {
        for (int i = 0; i < 50; ++i) {
          broken.AddFrame(stream.model(), stream.LinkPoses(), stream.Frame(i));
        }
        broken.Close();
      }(),
      Catch::Contains("ffmpeg"));
}
