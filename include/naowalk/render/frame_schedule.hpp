#pragma once
// Which output frames a stream of offered frames gives (sample and hold): output frame k shows
// simulated time t0 + k / fps, t0 the time of the first offered frame, and is the latest offered
// frame at or before that time, each offered frame holding until stream_period after it.

namespace naowalk::render {

class FrameSchedule {
 public:
  // fps in (0, 1000], stream_period > 0 s (InputError otherwise).
  FrameSchedule(double fps, double stream_period);

  // The output frames an offered frame at time t (s) would give now; 0: it is not shown.
  int Due(double t) const;
  // Offers the frame at t: returns Due(t) and counts those frames as given. InputError when t is
  // not finite or earlier than the previous offered frame's.
  int Take(double t);

 private:
  double fps_;
  double stream_period_;
  bool started_ = false;
  double t_first_ = 0.0;  // s, time of the first offered frame
  double t_last_ = 0.0;   // s, time of the latest offered frame
  int given_ = 0;         // output frames given so far
};

}  // namespace naowalk::render
