#pragma once
// The 50 Hz walk loop: every cycle the controller runs on the simulated robot, the registered
// observers see the cycle, and the physics advances one control period; it stops after the plan,
// at a fall, at a divergence of the physics, or when asked to.

#include <csignal>
#include <string>
#include <vector>

#include "naowalk/control/cycle_controller.hpp"
#include "naowalk/control/cycle_truth.hpp"
#include "naowalk/sim/nao_sim.hpp"
#include "walk_observer.hpp"

namespace naowalk::app {

// How a walk loop ended.
struct WalkLoopResult {
  bool fell = false;
  bool interrupted = false;  // stop was set
  std::string diverged;      // why the physics blew up ("simulation diverged at t = ..."), or ""
  double t_reached = 0.0;    // walk time simulated, s
  double t_standing = 0.0;   // walk time the robot was last seen standing, s
  double wall_s = 0.0;       // wall-clock time of the loop, s
};

class WalkLoop {
 public:
  // Observers see the cycles in the order they are added; they must outlive Run.
  void Add(WalkObserver& observer) { observers_.push_back(&observer); }

  // Runs cycles of controller, cycle_s apart, on robot from the robot's current state until the
  // controller is finished. stop is polled once per cycle (set by a SIGINT handler); realtime
  // paces the cycles to the wall clock.
  WalkLoopResult Run(sim::NaoSim& robot, control::CycleController& controller, double cycle_s,
                     const volatile std::sig_atomic_t& stop, bool realtime);

 private:
  std::vector<WalkObserver*> observers_;
};

// The simulation's truth in the support-sole frame of support: poses, contact CoP, ZMP and the
// true margin (contact CoP to the edge of the outlines of the soles carrying force).
control::CycleTruth TruthInSupportFrame(const sim::GroundTruth& truth, Foot support);

}  // namespace naowalk::app
