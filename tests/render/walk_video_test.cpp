#include "naowalk/render/walk_video.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "nao_scene_support.hpp"
#include "naowalk/common/error.hpp"
#include "naowalk/render/render_error.hpp"
#include "naowalk/render/robot_scene.hpp"
#include "render_test_support.hpp"

using naowalk::Foot;
using naowalk::InputError;
using naowalk::Iso3;
using naowalk::Vec3;
using naowalk::render::Image;
using naowalk::render::WalkFrame;
using naowalk::render::WalkVideo;
using naowalk::render::WalkVideoOptions;

namespace {

constexpr double kCycle = 0.02;  // s, the 50 Hz stream

// A 50 Hz stream of the NAO standing and sliding forward 0.1 m/s from time t0, with one planned
// footprint per foot; frame i is at t0 + i kCycle.
class StandingStream {
 public:
  explicit StandingStream(double t0) : model_(naowalk::testing::LoadNao()), t0_(t0) {
    footprints_ = {{Foot::kLeft, Iso3::Identity()}, {Foot::kRight, Iso3::Identity()}};
    footprints_[0].X_W_sole.translation() = Vec3(0.0, 0.05, 0.0);
    footprints_[1].X_W_sole.translation() = Vec3(0.0, -0.05, 0.0);
  }

  double Time(int i) const { return t0_ + i * kCycle; }
  double X(int i) const { return 0.1 * i * kCycle; }

  std::vector<Iso3> LinkPoses(int i) const {
    return naowalk::testing::StandingLinkPoses(model_, 0.31, X(i), 0.0);
  }

  WalkFrame Frame(int i) const {
    WalkFrame frame;
    frame.t = Time(i);
    frame.step = 0;
    frame.step_count = 3;
    frame.p_W_torso = Vec3(X(i), 0.0, 0.31);
    frame.footprints = footprints_;
    return frame;
  }

  // Offers frames 0 .. count-1 to video.
  void Feed(WalkVideo& video, int count) const {
    for (int i = 0; i < count; ++i) video.AddFrame(model_, LinkPoses(i), Frame(i));
  }

  // Frame i rendered directly, as the video should show it.
  Image Render(const WalkVideoOptions& options, int i) const {
    naowalk::render::RenderOptions render;
    render.width = options.width;
    render.height = options.height;
    render.fov_deg = options.fov_deg;
    naowalk::render::OffscreenRenderer renderer(render);
    naowalk::render::Scene scene;
    naowalk::render::AddRobotShapes(model_, LinkPoses(i), scene.shapes);
    const WalkFrame frame = Frame(i);
    naowalk::render::SetWalkFrame(frame, options.style, scene);
    return renderer.Render(scene, naowalk::render::FollowTorso(options.camera, frame.p_W_torso));
  }

  const naowalk::model::UrdfModel& model() const { return model_; }

 private:
  naowalk::model::UrdfModel model_;
  double t0_;
  std::vector<naowalk::render::PlannedFootprint> footprints_;
};

WalkVideoOptions SmallFrames(const std::string& dir, double fps) {
  WalkVideoOptions options;
  options.frames_dir = dir;
  options.width = 96;
  options.height = 72;
  options.fps = fps;
  return options;
}

int CountFiles(const std::filesystem::path& dir) {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++count;
  return count;
}

}  // namespace

TEST_CASE("WalkVideo picks fps frames per second of simulated time from the 50 Hz stream",
          "[render]") {
  const StandingStream stream(3.7);
  for (const double fps : {10.0, 25.0, 30.0, 50.0, 60.0}) {
    CAPTURE(fps);
    const naowalk::testing::TempDir dir("walk-video-fps");
    WalkVideo video(SmallFrames(dir.File("frames"), fps));
    int offered_due = 0;
    for (int i = 0; i < 50; ++i) {
      const int frames_due = video.FramesDue(stream.Time(i));
      offered_due += frames_due;
      const int before = video.frames_written();
      video.AddFrame(stream.model(), stream.LinkPoses(i), stream.Frame(i));
      CHECK(video.frames_written() - before == frames_due);
    }
    // One second of stream: fps output frames; every offered frame rendered at most once.
    CHECK(video.frames_written() == static_cast<int>(fps));
    CHECK(offered_due == static_cast<int>(fps));
    CHECK(video.frames_rendered() == static_cast<int>(std::min(fps, 50.0)));
    CHECK(CountFiles(dir.File("frames")) == static_cast<int>(fps));
  }
}

TEST_CASE("Each PNG frame is the latest stream frame at its time, and decodes", "[render]") {
  const StandingStream stream(0.0);
  const naowalk::testing::TempDir dir("walk-video-png");
  const WalkVideoOptions options = SmallFrames(dir.File("frames"), 30.0);
  WalkVideo video(options);
  stream.Feed(video, 10);  // 0.2 s: 6 output frames
  video.Close();
  REQUIRE(video.frames_written() == 6);
  for (int k = 0; k < 6; ++k) {
    CAPTURE(k);
    // Output frame k shows time k / 30 s: the stream frame floor(k 50 / 30).
    const int i = (k * 50) / 30;
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06d.png", k);
    const Image png = naowalk::testing::ReadPng(dir.File("frames/" + std::string(name)));
    CHECK(png.width == 96);
    CHECK(png.height == 72);
    CHECK(png.rgb == stream.Render(options, i).rgb);
    if (i > 0) CHECK(png.rgb != stream.Render(options, i - 1).rgb);
  }
}

TEST_CASE("A walk video has the expected frame count and size (ffprobe)", "[render]") {
  const StandingStream stream(1.0);
  const naowalk::testing::TempDir dir("walk-video-mp4");
  WalkVideoOptions options;
  options.video_path = dir.File("walk.mp4");
  options.frames_dir = dir.File("frames");
  options.width = 160;
  options.height = 120;
  options.fps = 20.0;
  options.camera.mode = naowalk::render::CameraMode::kSide;
  WalkVideo video(options);
  stream.Feed(video, 75);  // 1.5 s of stream: 30 frames at 20 fps
  video.Close();
  CHECK(video.frames_written() == 30);
  const std::string probe = naowalk::testing::RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,r_frame_rate -of default=noprint_wrappers=1 '" +
      options.video_path + "'");
  CHECK_THAT(probe, Catch::Contains("width=160\n"));
  CHECK_THAT(probe, Catch::Contains("height=120\n"));
  CHECK_THAT(probe, Catch::Contains("r_frame_rate=20/1"));
  CHECK_THAT(probe, Catch::Contains("nb_read_frames=30\n"));
  CHECK(CountFiles(dir.File("frames")) == 30);
}

TEST_CASE("WalkVideo rejects bad options, outputs and frames with clear errors", "[render]") {
  const naowalk::testing::TempDir dir("walk-video-errors");
  WalkVideoOptions none;
  CHECK_THROWS_WITH(WalkVideo(none), Catch::Contains("needs an output"));
  WalkVideoOptions bad_fps = SmallFrames(dir.File("a"), 0.0);
  CHECK_THROWS_WITH(WalkVideo(bad_fps), Catch::Contains("video fps must be in (0, 1000]"));
  WalkVideoOptions odd;
  odd.video_path = dir.File("odd.mp4");
  odd.width = 101;
  CHECK_THROWS_AS(WalkVideo(odd), InputError);
  WalkVideoOptions unwritable;
  unwritable.video_path = dir.File("missing/dir/walk.mp4");
  CHECK_THROWS_WITH(WalkVideo(unwritable), Catch::Contains("cannot write video file"));
  WalkVideoOptions no_ffmpeg;
  no_ffmpeg.video_path = dir.File("walk.mp4");
  no_ffmpeg.ffmpeg = dir.File("no-such-ffmpeg");
  CHECK_THROWS_AS(WalkVideo(no_ffmpeg), naowalk::render::RenderError);
  CHECK_THROWS_WITH(WalkVideo(no_ffmpeg), Catch::Contains("cannot start ffmpeg"));

  const StandingStream stream(0.0);
  WalkVideo video(SmallFrames(dir.File("frames"), 25.0));
  video.AddFrame(stream.model(), stream.LinkPoses(2), stream.Frame(2));
  CHECK_THROWS_WITH(video.AddFrame(stream.model(), stream.LinkPoses(1), stream.Frame(1)),
                    Catch::Contains("walk frame time must be at or after"));
  const std::vector<Iso3> poses = stream.LinkPoses(3);
  CHECK_THROWS_AS(video.AddFrame(stream.model(), std::span(poses).first(3), stream.Frame(3)),
                  InputError);
  video.Close();
  CHECK_THROWS_WITH(video.AddFrame(stream.model(), poses, stream.Frame(3)),
                    Catch::Contains("already closed"));
}
