// What watches a run: the executor tells its observers each robot action as it ends, the way
// the engine tells an engine::Observer each event (the engine knows no actions, so this is the
// agents' level of the same pattern). The trace recorder and the rule monitor are observers.
//   class Counter : public ExecutionObserver { void onActionEnded(...) override { ++n; } };
#pragma once

#include "agents/fleet.hpp"
#include "agents/itinerary.hpp"

namespace trussmorph::agents {

class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  // `op` of `robot` ran from `start` to `end` (now); its effect on the structure, the robot's
  // grips and its pod is applied, its pose not yet. A robot's start row is an Action::start op
  // at time 0 (bar and node where it starts; none in the depot).
  virtual void onActionEnded(const RobotState& robot, const Op& op, double start, double end) = 0;
};

}  // namespace trussmorph::agents
