#pragma once
// The walk's video as an observer: the cycles a frame shows are turned into the messages the log
// carries and drawn from them (lcm_io::WalkFrameBuilder), exactly as `naowalk render` redraws
// the log. The drawing and encoding run on a worker thread beside the walk.

#include <memory>
#include <vector>

#include "naowalk/lcm_io/walk_frame_builder.hpp"
#include "naowalk/lipm/footstep.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/render/background_walk_video.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

class VideoObserver : public WalkObserver {
 public:
  // Opens the video (InputError when ffmpeg or OSMesa cannot start). model and footsteps must
  // outlive the observer; footsteps are read at every frame (a walk may add to them).
  VideoObserver(const render::WalkVideoOptions& options, const model::UrdfModel& model,
                const std::vector<lipm::Footstep>& footsteps, int step_count);

  void OnCycle(const WalkCycle& cycle) override;
  // Finishes the video (the queued frames first; the destructor does too, without reporting).
  void OnWalkEnd() override;

 private:
  const model::UrdfModel& model_;
  const std::vector<lipm::Footstep>& footsteps_;
  std::unique_ptr<render::BackgroundWalkVideo> video_;
  lcm_io::WalkFrameBuilder frames_;
  std::size_t shown_footsteps_ = 0;  // footsteps_.size() when frames_ last took them
  naowalk::walk_state_t state_;
  naowalk::stability_t stability_;
};

}  // namespace naowalk::app
