#pragma once
// A walk controller as the walk loop drives it: one cycle at a time on a robot, until it says the
// walk is over. The paper's open-loop controller and the balance walk are the two.

#include "naowalk/common/robot.hpp"
#include "naowalk/control/cycle_record.hpp"

namespace naowalk::control {

class CycleController {
 public:
  virtual ~CycleController() = default;
  // Runs the cycle at walk time t (s since the walk's start) and returns its record.
  virtual const CycleRecord& Cycle(Robot& robot, double t) = 0;
  // No cycle with this 0-based index is to run: the walk is over.
  virtual bool Finished(int cycle) const = 0;
};

}  // namespace naowalk::control
