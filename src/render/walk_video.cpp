#include "naowalk/render/walk_video.hpp"

#include <algorithm>
#include <cmath>

#include "naowalk/common/error.hpp"
#include "naowalk/render/robot_scene.hpp"

namespace naowalk::render {

namespace {

// Output frames closer than this (in frames) to an offered frame's hold boundary count as
// outside it, so times built from whole control cycles round the same way every time.
constexpr double kFrameTolerance = 1e-6;

RenderOptions ToRenderOptions(const WalkVideoOptions& options) {
  RequireInput(std::isfinite(options.fps) && options.fps > 0.0 && options.fps <= 1000.0,
               "video fps", "in (0, 1000] frames per second", options.fps);
  RequireInput(std::isfinite(options.stream_period) && options.stream_period > 0.0, "stream period",
               "finite and > 0 s", options.stream_period);
  if (options.video_path.empty() && options.frames_dir.empty()) {
    throw InputError("a walk video needs an output: a video file or a frames directory");
  }
  RenderOptions render;
  render.width = options.width;
  render.height = options.height;
  render.fov_deg = options.fov_deg;
  Validate(render);
  return render;
}

}  // namespace

WalkVideo::WalkVideo(const WalkVideoOptions& options)
    : options_(options), renderer_(ToRenderOptions(options)) {
  Validate(FollowTorso(options_.camera, Vec3::Zero()));
  if (!options_.frames_dir.empty()) frames_.emplace(options_.frames_dir);
  if (!options_.video_path.empty()) {
    VideoOptions video;
    video.fps = options_.fps;
    video.ffmpeg = options_.ffmpeg;
    video_ =
        std::make_unique<VideoWriter>(options_.video_path, options_.width, options_.height, video);
  }
}

WalkVideo::~WalkVideo() = default;

int WalkVideo::FramesDue(double t) const {
  const double t_first = t_first_.value_or(t);
  const double frames_until = (t - t_first + options_.stream_period) * options_.fps;
  // Output frame 0 (at t_first) always falls in the first offered frame's hold.
  const int total = std::max(1, static_cast<int>(std::ceil(frames_until - kFrameTolerance)));
  return std::max(0, total - frames_written_);
}

void WalkVideo::AddFrame(const model::UrdfModel& model, std::span<const Iso3> X_W_links,
                         const WalkFrame& frame) {
  if (closed_) throw InputError("the walk video is already closed");
  RequireFinite("walk frame time", frame.t);
  RequireInput(X_W_links.size() == model.links.size(), "robot link pose count",
               "the model's link count " + std::to_string(model.links.size()),
               static_cast<double>(X_W_links.size()));
  if (t_first_) {
    RequireInput(frame.t >= t_last_, "walk frame time",
                 "at or after the previous frame's " + std::to_string(t_last_) + " s", frame.t);
  }
  const int due = FramesDue(frame.t);
  if (!t_first_) t_first_ = frame.t;
  t_last_ = frame.t;
  if (due == 0) return;
  scene_.shapes.clear();
  AddRobotShapes(model, X_W_links, scene_.shapes);
  SetWalkFrame(frame, options_.style, scene_);
  const Image image = renderer_.Render(scene_, FollowTorso(options_.camera, frame.p_W_torso));
  ++frames_rendered_;
  for (int i = 0; i < due; ++i) {
    if (frames_) frames_->Write(image);
    if (video_) video_->WriteFrame(image);
    ++frames_written_;
  }
}

void WalkVideo::Close() {
  if (closed_) return;
  closed_ = true;
  if (video_) video_->Close();
}

}  // namespace naowalk::render
