// A lower bound on the makespan of any run of a plan with K robots under a timing model: the
// longest chain of dependent moves at their minimum durations, or the total minimum work shared
// by K robots, whichever is larger (docs/simulator.md, "Lower bound").
//   LowerBound b = lowerBound(tasks, index, timing, 8);
//   double efficiency = b.seconds / result.makespan;
#pragma once

#include <span>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

struct LowerBound {
  double criticalPath = 0;  // along the element and bar edges of the dependency graph
  double work = 0;          // the sum of the moves' minimum durations
  double seconds = 0;       // max(criticalPath, work / robots)
};

LowerBound lowerBound(std::span<const Task> tasks, const BarIndex& index, const HingeTiming& timing, int robots);

// lower bound / makespan, 1 when both are 0 (a plan without moves).
double efficiency(double lowerBound, double makespan);

}  // namespace trussmorph::agents
