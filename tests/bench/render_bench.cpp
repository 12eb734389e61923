// Render benchmark: frames per second of a humanoid-like scene (31 primitives, floor grid,
// footprints, area of support, CoP markers, a path and three text lines) at 640x480 and 1280x720,
// and the wall time to encode a video of it through ffmpeg against the video's duration.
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
#include "naowalk/render/frame_dir_writer.hpp"
#include "naowalk/render/offscreen_renderer.hpp"
#include "naowalk/render/video_writer.hpp"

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
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("naowalk-render-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EncodeBench(640, 480, 250, dir);
  std::filesystem::remove_all(dir);
  return 0;
}
