#include "naowalk/render/frame_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "naowalk/common/error.hpp"

namespace naowalk::render {

namespace {

// Output frames closer than this (in frames) to an offered frame's hold boundary count as
// outside it, so times built from whole control cycles round the same way every time.
constexpr double kFrameTolerance = 1e-6;

}  // namespace

FrameSchedule::FrameSchedule(double fps, double stream_period)
    : fps_(fps), stream_period_(stream_period) {
  RequireInput(std::isfinite(fps) && fps > 0.0 && fps <= 1000.0, "video fps",
               "in (0, 1000] frames per second", fps);
  RequireInput(std::isfinite(stream_period) && stream_period > 0.0, "stream period",
               "finite and > 0 s", stream_period);
}

int FrameSchedule::Due(double t) const {
  const double t_first = started_ ? t_first_ : t;
  const double frames_until = (t - t_first + stream_period_) * fps_;
  // Output frame 0 (at t_first) always falls in the first offered frame's hold.
  const int total = std::max(1, static_cast<int>(std::ceil(frames_until - kFrameTolerance)));
  return std::max(0, total - given_);
}

int FrameSchedule::Take(double t) {
  RequireFinite("walk frame time", t);
  if (started_) {
    RequireInput(t >= t_last_, "walk frame time",
                 "at or after the previous frame's " + std::to_string(t_last_) + " s", t);
  }
  const int due = Due(t);
  if (!started_) t_first_ = t;
  started_ = true;
  t_last_ = t;
  given_ += due;
  return due;
}

}  // namespace naowalk::render
