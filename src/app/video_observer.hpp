#pragma once
// The walk's video as an observer: the cycles a frame shows are turned into the messages the log
// carries and drawn from them (lcm_io::WalkFrameBuilder), exactly as `naowalk render` redraws
// the log.

#include <memory>

#include "naowalk/lcm_io/walk_frame_builder.hpp"
#include "naowalk/lipm/walk_plan.hpp"
#include "naowalk/model/urdf_model.hpp"
#include "naowalk/render/walk_video.hpp"
#include "naowalk/stability_t.hpp"
#include "naowalk/walk_state_t.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

class VideoObserver : public WalkObserver {
 public:
  // Opens the video (InputError when ffmpeg or OSMesa cannot start). model and plan must outlive
  // the observer.
  VideoObserver(const render::WalkVideoOptions& options, const model::UrdfModel& model,
                const lipm::WalkPlan& plan);

  void OnCycle(const WalkCycle& cycle) override;
  // Finishes the video.
  void OnWalkEnd() override;

 private:
  const model::UrdfModel& model_;
  const lipm::WalkPlan& plan_;
  std::unique_ptr<render::WalkVideo> video_;
  lcm_io::WalkFrameBuilder frames_;
  naowalk::walk_state_t state_;
  naowalk::stability_t stability_;
};

}  // namespace naowalk::app
