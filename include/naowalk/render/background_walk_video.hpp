#pragma once
// A WalkVideo on a thread of its own: the caller's frames are copied into a bounded queue and
// rendered (OSMesa) and encoded (ffmpeg) there, so a simulation and its video share the cores.
// The frames are those WalkVideo writes for the same stream.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "naowalk/common/types.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/render/frame_schedule.hpp"
#include "naowalk/render/walk_frame.hpp"
#include "naowalk/render/walk_video.hpp"

namespace naowalk::render {

class BackgroundWalkVideo {
 public:
  // Opens the WalkVideo on the worker thread (its OSMesa context lives and dies there) and throws
  // what its constructor throws. queue_frames (>= 1): offered frames that may wait to be drawn.
  explicit BackgroundWalkVideo(const WalkVideoOptions& options, std::size_t queue_frames = 8);
  // Closes the video (every queued frame is written first), without reporting a failure.
  ~BackgroundWalkVideo();
  BackgroundWalkVideo(const BackgroundWalkVideo&) = delete;
  BackgroundWalkVideo& operator=(const BackgroundWalkVideo&) = delete;

  // As WalkVideo::FramesDue.
  int FramesDue(double t) const;
  // As WalkVideo::AddFrame, the drawing left to the worker: copies the frame when it is shown,
  // waiting while the queue is full. model must outlive Close. InputError for a bad frame at
  // once; the worker's RenderError at a later AddFrame or Close.
  void AddFrame(const model::UrdfModel& model, std::span<const Iso3> X_W_links,
                const WalkFrame& frame);
  // Draws what is queued, finishes the video and stops the worker; rethrows the worker's error.
  // Later calls do nothing; AddFrame after it throws InputError.
  void Close();

 private:
  struct Job {
    const model::UrdfModel* model = nullptr;
    std::vector<Iso3> X_W_links;
    std::vector<PlannedFootprint> footprints;  // frame.footprints views them
    WalkFrame frame;
  };

  void Work(const WalkVideoOptions& options);
  void Stop();  // queues the end, joins the worker

  FrameSchedule schedule_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool ending_ = false;       // no more jobs: the worker closes the video when the queue is empty
  bool opened_ = false;       // the worker's WalkVideo is open (or failed to: error_)
  std::exception_ptr error_;  // the worker's failure
  bool closed_ = false;
  std::thread worker_;
};

}  // namespace naowalk::render
