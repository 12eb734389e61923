// Render benchmark: frames per second of a humanoid-like scene (31 primitives, floor grid,
// footprints, area of support, CoP markers, a path and three text lines) and of the NAO URDF walk
// frame (the project's NAO, standing, with the planned footprints, AoS, both CoPs and the overlay
// text, built per frame as WalkVideo builds it) at 640x480 and 1280x720; the wall time to encode
// a video through ffmpeg against the video's duration; and WalkVideo recording the default walk's
// length (16.5 s of 50 Hz frames) to an MP4 at 25 fps.
// Usage: render_bench [frames per repetition, default 200]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "humanoid_scene_support.hpp"
#include "nao_scene_support.hpp"
#include "naowalk/render/frame_dir_writer.hpp"
#include "naowalk/render/offscreen_renderer.hpp"
#include "naowalk/render/robot_scene.hpp"
#include "naowalk/render/video_writer.hpp"
#include "naowalk/render/walk_frame.hpp"
#include "naowalk/render/walk_video.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using naowalk::render::Camera;
using naowalk::render::Image;
using naowalk::render::Scene;

constexpr int kRepetitions = 5;
constexpr double kVideoFps = 25.0;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Frame i of a walk-like sequence: the robot and the camera target slide forward, the text changes.
Scene FrameScene(const Scene& base, int i, Camera& camera) {
  Scene scene = base;
  const double x = 0.002 * i;
  for (naowalk::render::Shape& shape : scene.shapes) shape.X_WS.translation().x() += x;
  scene.floor.centre_W.x() = x;
  char time_line[64];
  std::snprintf(time_line, sizeof(time_line), "t = %.3f s", i / kVideoFps);
  scene.text.lines[0] = time_line;
  camera.target_W = naowalk::Vec3(x, 0.0, 0.3);
  return scene;
}

// Median frames per second over kRepetitions runs of `frames` renders at width x height.
double RenderFps(int width, int height, int frames) {
  naowalk::render::RenderOptions options;
  options.width = width;
  options.height = height;
  naowalk::render::OffscreenRenderer renderer(options);
  const Scene base = naowalk::testing::HumanoidScene();
  Camera camera;
  for (int i = 0; i < 10; ++i) renderer.Render(FrameScene(base, i, camera), camera);  // warm-up
  std::vector<double> fps;
  for (int r = 0; r < kRepetitions; ++r) {
    const auto start = Clock::now();
    for (int i = 0; i < frames; ++i) renderer.Render(FrameScene(base, i, camera), camera);
    fps.push_back(frames / Seconds(start));
  }
  return Median(fps);
}

// The NAO walking-frame stream: the robot standing and sliding forward 0.1 m/s, two planned
// footprints per 0.07 m ahead, the left sole's AoS, both CoPs moving inside it.
class NaoStream {
 public:
  NaoStream() : model_(naowalk::testing::LoadNao()) {
    for (int i = 0; i < 12; ++i) {
      naowalk::render::PlannedFootprint footprint;
      footprint.foot = i % 2 == 0 ? naowalk::Foot::kLeft : naowalk::Foot::kRight;
      footprint.X_W_sole.translation() = naowalk::Vec3(0.035 * i, i % 2 == 0 ? 0.05 : -0.05, 0.0);
      footprints_.push_back(footprint);
    }
  }

  // Frame i (50 Hz): fills X_W_links and returns the walk frame.
  naowalk::render::WalkFrame Frame(int i, std::vector<naowalk::Iso3>& X_W_links) const {
    const double x = 0.002 * i;
    X_W_links = naowalk::testing::StandingLinkPoses(model_, 0.31, x, 0.0);
    naowalk::render::WalkFrame frame;
    frame.t = 0.02 * i;
    frame.step = i / 100;
    frame.step_count = 8;
    frame.p_W_torso = naowalk::Vec3(x, 0.0, 0.31);
    frame.footprints = footprints_;
    naowalk::render::FrameStability stability;
    stability.X_W_S.translation() = naowalk::Vec3(x, 0.05, 0.0);
    stability.aos_S = {naowalk::Vec2(-0.048, -0.038), naowalk::Vec2(0.114, -0.038),
                       naowalk::Vec2(0.114, 0.048), naowalk::Vec2(-0.048, 0.048)};
    stability.cop_S = naowalk::Vec2(0.02 + 0.02 * std::sin(0.1 * i), 0.0);
    stability.margin = 0.03;
    stability.cop_gt_S = naowalk::Vec2(0.02, 0.01 * std::cos(0.1 * i));
    stability.margin_gt = 0.028;
    frame.stability = stability;
    return frame;
  }

  const naowalk::model::UrdfModel& model() const { return model_; }

 private:
  naowalk::model::UrdfModel model_;
  std::vector<naowalk::render::PlannedFootprint> footprints_;
};

// Median frames per second over kRepetitions runs of `frames` NAO walk frames, each scene built
// from the model and link poses (AddRobotShapes + SetWalkFrame) and rendered.
double NaoFps(const NaoStream& stream, int width, int height, int frames) {
  naowalk::render::RenderOptions options;
  options.width = width;
  options.height = height;
  naowalk::render::OffscreenRenderer renderer(options);
  const naowalk::render::CameraRig rig;
  std::vector<naowalk::Iso3> X_W_links;
  std::vector<naowalk::render::WalkFrame> walk;
  std::vector<std::vector<naowalk::Iso3>> poses;
  for (int i = 0; i < frames; ++i) {
    walk.push_back(stream.Frame(i, X_W_links));
    poses.push_back(X_W_links);
  }
  Scene scene;
  const auto draw = [&](int i) {
    scene.shapes.clear();
    naowalk::render::AddRobotShapes(stream.model(), poses[static_cast<std::size_t>(i)],
                                    scene.shapes);
    naowalk::render::SetWalkFrame(walk[static_cast<std::size_t>(i)], {}, scene);
    renderer.Render(scene,
                    naowalk::render::FollowTorso(rig, walk[static_cast<std::size_t>(i)].p_W_torso));
  };
  for (int i = 0; i < 10; ++i) draw(i);  // warm-up
  std::vector<double> fps;
  for (int r = 0; r < kRepetitions; ++r) {
    const auto start = Clock::now();
    for (int i = 0; i < frames; ++i) draw(i);
    fps.push_back(frames / Seconds(start));
  }
  return Median(fps);
}

// WalkVideo recording `seconds` of the 50 Hz NAO stream to an MP4 (link poses computed only for
// the frames it renders, as the walk does): median wall time over 3 runs.
void WalkVideoBench(const NaoStream& stream, double seconds, const std::filesystem::path& dir) {
  const int cycles = static_cast<int>(std::lround(seconds / 0.02));
  std::vector<double> wall;
  int written = 0;
  for (int r = 0; r < 3; ++r) {
    naowalk::render::WalkVideoOptions options;
    options.video_path = (dir / "walk.mp4").string();
    const auto start = Clock::now();
    naowalk::render::WalkVideo video(options);
    std::vector<naowalk::Iso3> X_W_links;
    for (int i = 0; i < cycles; ++i) {
      if (video.FramesDue(0.02 * i) == 0) continue;
      const naowalk::render::WalkFrame frame = stream.Frame(i, X_W_links);
      video.AddFrame(stream.model(), X_W_links, frame);
    }
    video.Close();
    wall.push_back(Seconds(start));
    written = video.frames_written();
  }
  std::printf(
      "WalkVideo 640x480 25 fps, %.1f s of walk (%d cycles -> %d frames): median %.3f s "
      "(%.2f x the walk's duration)\n",
      seconds, cycles, written, Median(wall), Median(wall) / seconds);
}

std::vector<Image> RenderFrames(int width, int height, int frames) {
  naowalk::render::RenderOptions options;
  options.width = width;
  options.height = height;
  naowalk::render::OffscreenRenderer renderer(options);
  const Scene base = naowalk::testing::HumanoidScene();
  Camera camera;
  std::vector<Image> images;
  for (int i = 0; i < frames; ++i)
    images.push_back(renderer.Render(FrameScene(base, i, camera), camera));
  return images;
}

void EncodeBench(int width, int height, int frames, const std::filesystem::path& dir) {
  const std::vector<Image> images = RenderFrames(width, height, frames);
  const double duration = frames / kVideoFps;
  std::vector<double> encode;
  for (int r = 0; r < 3; ++r) {
    const auto start = Clock::now();
    naowalk::render::VideoWriter video((dir / "bench.mp4").string(), width, height,
                                       naowalk::render::VideoOptions{.fps = kVideoFps});
    for (const Image& image : images) video.WriteFrame(image);
    video.Close();
    encode.push_back(Seconds(start));
  }
  // Render and encode together, as `walk --video` will.
  std::vector<double> both;
  for (int r = 0; r < 3; ++r) {
    naowalk::render::RenderOptions options;
    options.width = width;
    options.height = height;
    const auto start = Clock::now();
    naowalk::render::OffscreenRenderer renderer(options);
    naowalk::render::VideoWriter video((dir / "bench.mp4").string(), width, height,
                                       naowalk::render::VideoOptions{.fps = kVideoFps});
    const Scene base = naowalk::testing::HumanoidScene();
    Camera camera;
    for (int i = 0; i < frames; ++i)
      video.WriteFrame(renderer.Render(FrameScene(base, i, camera), camera));
    video.Close();
    both.push_back(Seconds(start));
  }
  const double size_mb = static_cast<double>(std::filesystem::file_size(dir / "bench.mp4")) / 1e6;
  std::printf(
      "encode %dx%d, %d frames (%.1f s of video at %.0f fps, %.2f MB): median %.3f s "
      "(%.0f frames/s, %.2f x the video's duration)\n",
      width, height, frames, duration, kVideoFps, size_mb, Median(encode), frames / Median(encode),
      Median(encode) / duration);
  std::printf("render + encode %dx%d, %d frames: median %.3f s (%.2f x the video's duration)\n",
              width, height, frames, Median(both), Median(both) / duration);
  std::vector<double> png;
  for (int r = 0; r < 3; ++r) {
    naowalk::render::FrameDirWriter writer((dir / ("frames" + std::to_string(r))).string());
    const auto start = Clock::now();
    for (int i = 0; i < std::min(frames, 50); ++i)
      writer.Write(images[static_cast<std::size_t>(i)]);
    png.push_back(Seconds(start) / std::min(frames, 50));
  }
  std::printf("PNG frames %dx%d: median %.2f ms per frame\n", width, height, 1e3 * Median(png));
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  std::printf("render_bench: %u hardware threads, %d frames per repetition, median of %d\n",
              std::thread::hardware_concurrency(), frames, kRepetitions);
  for (const auto& [w, h] : {std::pair{640, 480}, {1280, 720}}) {
    std::printf("render %dx%d: median %.1f frames/s\n", w, h, RenderFps(w, h, frames));
  }
  const NaoStream nao;
  std::printf("NAO URDF walk frame: %d visuals\n", naowalk::render::VisualCount(nao.model()));
  for (const auto& [w, h] : {std::pair{640, 480}, {1280, 720}}) {
    std::printf("NAO walk frame %dx%d: median %.1f frames/s\n", w, h, NaoFps(nao, w, h, frames));
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("naowalk-render-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EncodeBench(640, 480, 250, dir);
  WalkVideoBench(nao, 16.5, dir);  // the default walk: 2 x 1.5 s + 6 x 2.25 s
  std::filesystem::remove_all(dir);
  return 0;
}
