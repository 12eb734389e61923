#include "naowalk/render/background_walk_video.hpp"

#include <string>
#include <utility>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

BackgroundWalkVideo::BackgroundWalkVideo(const WalkVideoOptions& options, std::size_t queue_frames)
    : schedule_(options.fps, options.stream_period), capacity_(queue_frames) {
  RequireInput(queue_frames >= 1, "video queue frames", ">= 1", static_cast<double>(queue_frames));
  worker_ = std::thread([this, options] { Work(options); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return opened_; });
  if (error_) {
    lock.unlock();
    worker_.join();
    std::rethrow_exception(error_);
  }
}

BackgroundWalkVideo::~BackgroundWalkVideo() {
  if (!closed_) Stop();
}

int BackgroundWalkVideo::FramesDue(double t) const { return schedule_.Due(t); }

void BackgroundWalkVideo::AddFrame(const model::UrdfModel& model, std::span<const Iso3> X_W_links,
                                   const WalkFrame& frame) {
  if (closed_) throw InputError("the walk video is already closed");
  RequireFinite("walk frame time", frame.t);
  RequireInput(X_W_links.size() == model.links.size(), "robot link pose count",
               "the model's link count " + std::to_string(model.links.size()),
               static_cast<double>(X_W_links.size()));
  if (schedule_.Take(frame.t) == 0) return;  // the worker's video would not show it either
  Job job;
  job.model = &model;
  job.X_W_links.assign(X_W_links.begin(), X_W_links.end());
  job.footprints.assign(frame.footprints.begin(), frame.footprints.end());
  job.frame = frame;
  job.frame.footprints = job.footprints;  // the vector's buffer moves with it
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return jobs_.size() < capacity_ || error_; });
  if (error_) std::rethrow_exception(error_);
  jobs_.push_back(std::move(job));
  changed_.notify_all();
}

void BackgroundWalkVideo::Close() {
  if (closed_) return;
  Stop();
  if (error_) std::rethrow_exception(error_);
}

void BackgroundWalkVideo::Stop() {
  closed_ = true;
  {
    const std::lock_guard lock(mutex_);
    ending_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundWalkVideo::Work(const WalkVideoOptions& options) {
  std::unique_ptr<WalkVideo> video;
  try {
    video = std::make_unique<WalkVideo>(options);
  } catch (...) {
    const std::lock_guard lock(mutex_);
    error_ = std::current_exception();
  }
  {
    const std::lock_guard lock(mutex_);
    opened_ = true;
  }
  changed_.notify_all();
  if (!video) return;
  try {
    while (true) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !jobs_.empty() || ending_; });
        if (jobs_.empty()) break;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      changed_.notify_all();
      video->AddFrame(*job.model, job.X_W_links, job.frame);
    }
    video->Close();
  } catch (...) {
    const std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    jobs_.clear();
  }
  changed_.notify_all();
}

}  // namespace naowalk::render
