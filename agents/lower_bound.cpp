#include "agents/lower_bound.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "agents/move_dependencies.hpp"

namespace trussmorph::agents {

LowerBound lowerBound(std::span<const Task> tasks, const BarIndex& index, const HingeTiming& timing, int robots) {
  const std::vector<double> seconds = minimumSeconds(tasks, index, timing);
  const MoveDependencies deps = orderDependencies(tasks, index.size());
  LowerBound b;
  b.criticalPath = criticalPath(deps, seconds, EdgeKinds::order).seconds;
  b.work = std::accumulate(seconds.begin(), seconds.end(), 0.0);
  b.seconds = std::max(b.criticalPath, b.work / robots);
  return b;
}

double efficiency(double lowerBound, double makespan) { return makespan > 0 ? lowerBound / makespan : 1.0; }

}  // namespace trussmorph::agents
