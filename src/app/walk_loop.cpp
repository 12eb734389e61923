#include "walk_loop.hpp"

#include <chrono>
#include <thread>

#include "naowalk/lcm_io/cycle_messages.hpp"
#include "naowalk/stability/sole_support.hpp"

namespace naowalk::app {

namespace {

using WallClock = std::chrono::steady_clock;

// A foot touches the ground when it carries more than this, N (about 1 % of the NAO's weight).
constexpr double kContactForceN = 0.5;

}  // namespace

control::CycleTruth TruthInSupportFrame(const sim::GroundTruth& truth, Foot support) {
  control::CycleTruth out;
  out.X_W_torso = truth.X_W_torso;
  const Iso3 X_S_W = truth.X_W_sole[static_cast<std::size_t>(support)].inverse();
  const std::array<Iso3, 2> X_S_sole{X_S_W * truth.X_W_sole[0], X_S_W * truth.X_W_sole[1]};
  const std::array<bool, 2> contact{truth.feet[0].normal_force > kContactForceN,
                                    truth.feet[1].normal_force > kContactForceN};
  out.p_S_torso = X_S_W * truth.X_W_torso.translation();
  out.p_S_swing = X_S_sole[1 - static_cast<std::size_t>(support)].translation();
  out.cop_valid = truth.total_normal_force > kContactForceN;
  out.cop_S = (X_S_W * truth.p_W_cop).head<2>();
  out.zmp_S = (X_S_W * truth.p_W_zmp).head<2>();
  const stability::SoleSupport support_polygon = stability::SupportOfSoles(X_S_sole, contact);
  out.margin_valid = out.cop_valid && support_polygon.size >= 3;
  out.margin_m = out.margin_valid ? stability::SupportMargin(support_polygon, out.cop_S) : 0.0;
  return out;
}

WalkLoopResult WalkLoop::Run(sim::NaoSim& robot, control::CycleController& controller,
                             double cycle_s, const volatile std::sig_atomic_t& stop,
                             bool realtime) {
  WalkLoopResult result;
  const WallClock::time_point wall_start = WallClock::now();
  for (int k = 0; !controller.Finished(k); ++k) {
    const double t = k * cycle_s;
    const control::CycleRecord& record = controller.Cycle(robot, t);
    const sim::GroundTruth& truth = robot.Truth();  // read before the next Advance
    const control::CycleTruth truth_S = TruthInSupportFrame(truth, record.sample.support);
    const WalkCycle cycle{k, t, lcm_io::ToUtime(robot.TimeS()), record, truth, truth_S};
    for (WalkObserver* observer : observers_) observer->OnCycle(cycle);

    const double t_robot = robot.TimeS();
    try {
      robot.Advance(cycle_s);
    } catch (const sim::SimulationDiverged& e) {
      result.diverged = e.what();
      result.t_reached = t + (e.TimeS() - t_robot);
      break;
    }
    result.t_reached = t + cycle_s;
    if (robot.HasFallen()) {
      result.fell = true;
      break;
    }
    result.t_standing = result.t_reached;
    if (stop) {
      result.interrupted = true;
      break;
    }
    if (realtime) {
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<WallClock::duration>(
                                        std::chrono::duration<double>(result.t_reached)));
    }
  }
  result.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  for (WalkObserver* observer : observers_) observer->OnWalkEnd();
  return result;
}

}  // namespace naowalk::app
