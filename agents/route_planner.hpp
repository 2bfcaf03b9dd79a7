// Shortest-time robot routes over the bars: Dijkstra (Boost.Graph) on (bar, end) states, where
// moving to the other end of a bar is a translate and moving to another bar at the same node a step.
//   RoutePlanner routes(index, timing);
//   auto r = routes.shortest(sources, [&](const RouteState& s) { return usable(s.bar); }, isGoal);  // nullopt: none
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"

namespace trussmorph::agents {

// A robot gripping `bar` with its hinge at the bar's end `end` (0: bar.a, 1: bar.b).
struct RouteState {
  std::size_t bar = 0;
  int end = 0;
  bool operator==(const RouteState&) const = default;
};

// Consecutive states differ either in the end (translate) or in the bar at the same node (step).
using Route = std::vector<RouteState>;

class RoutePlanner {
 public:
  // Step weights estimate a step as grip + release + a swing from straight to the bars' angle;
  // the executor times the real motion from the robot's pose (docs/simulator.md).
  RoutePlanner(const BarIndex& index, const HingeTiming& timing);
  ~RoutePlanner();
  RoutePlanner(const RoutePlanner&) = delete;
  RoutePlanner& operator=(const RoutePlanner&) = delete;

  // The cheapest route from any of `sources` to a state satisfying `goal`, over states for
  // which `usable` holds (unusable sources are skipped); reaching a goal state g costs
  // `extra(g)` seconds more when `extra` is given. The route starts at the source it used.
  std::optional<Route> shortest(std::span<const RouteState> sources, const std::function<bool(const RouteState&)>& usable,
                                const std::function<bool(const RouteState&)>& goal,
                                const std::function<double(const RouteState&)>& extra = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trussmorph::agents
