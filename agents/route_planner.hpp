// Shortest-time robot routes over the bars: Dijkstra on (bar, end) states, where moving to the
// other end of a bar is a translate and moving to another bar at the same node a step.
//   RoutePlanner routes(index, timing);
//   auto r = routes.shortest(sources, [&](const RouteState& s) { return usable(s.bar); }, isGoal);  // nullopt: none
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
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

  // The cheapest route from any of `sources` (distinct) to a state satisfying `goal`, over
  // states for which `usable` holds (unusable sources are skipped); reaching a goal state g
  // costs `extra(g)` seconds more. The route starts at the source it used. The search stops
  // once no state left can beat the best goal, and costs O(states visited), not O(all states).
  // Among equally cheap routes it picks the one Boost.Graph's dijkstra_shortest_paths (4-ary
  // heap, the same arc order) picked, which the simulator used first: traces stay the same.
  template <class Usable, class Goal, class Extra>
  std::optional<Route> shortest(std::span<const RouteState> sources, Usable usable, Goal goal, Extra extra) const;
  template <class Usable, class Goal>
  std::optional<Route> shortest(std::span<const RouteState> sources, Usable usable, Goal goal) const {
    return shortest(sources, usable, goal, [](const RouteState&) { return 0.0; });
  }

 private:
  struct Arc {
    std::uint32_t to = 0;
    double seconds = 0;
  };
  enum Colour : char { white, grey, black };
  static constexpr std::uint32_t kNotInHeap = static_cast<std::uint32_t>(-1);
  // One vertex's search state, in one place (the search is bound by memory accesses).
  struct Visit {
    double distance = std::numeric_limits<double>::infinity();
    std::uint32_t predecessor = 0;
    std::uint32_t position = kNotInHeap;  // in heap_
    Colour colour = white;
  };
  struct HeapEntry {
    double distance = 0;
    std::uint32_t vertex = 0;
  };

  static std::size_t vertexOf(const RouteState& s) { return 2 * s.bar + static_cast<std::size_t>(s.end); }
  static RouteState stateOf(std::size_t v) { return RouteState{v / 2, static_cast<int>(v % 2)}; }

  void discover(std::size_t v, double distance, std::size_t predecessor) const;
  void push(std::size_t v) const;
  std::size_t pop() const;
  void decrease(std::size_t v, double distance, std::size_t predecessor) const;
  void siftUp(std::size_t position) const;
  void siftDown() const;
  // The route to `v` back from its source, if any; every search state is reset for the next search.
  std::optional<Route> finish(std::optional<std::size_t> v) const;

  std::vector<std::size_t> first_;  // arcs of vertex v: arcs_[first_[v], first_[v + 1])
  std::vector<Arc> arcs_;
  // search state, white / infinite outside a search
  mutable std::vector<Visit> visits_;
  mutable std::vector<HeapEntry> heap_;        // 4-ary min-heap on distance
  mutable std::vector<std::size_t> touched_;   // vertices discovered in this search
};

template <class Usable, class Goal, class Extra>
std::optional<Route> RoutePlanner::shortest(std::span<const RouteState> sources, Usable usable, Goal goal,
                                            Extra extra) const {
  for (const RouteState& s : sources) {
    if (usable(s)) discover(vertexOf(s), 0.0, vertexOf(s));
  }
  if (touched_.empty()) return std::nullopt;
  for (std::size_t v : touched_) push(v);
  std::optional<std::size_t> best;
  double bestCost = std::numeric_limits<double>::infinity();
  while (!heap_.empty()) {
    const std::size_t u = pop();
    const double d = visits_[u].distance;
    if (best && d >= bestCost) break;
    const RouteState at = stateOf(u);
    if (goal(at)) {
      const double cost = d + extra(at);
      if (!best || cost < bestCost) {
        best = u;
        bestCost = cost;
      }
    }
    for (std::size_t a = first_[u]; a < first_[u + 1]; ++a) {
      const std::size_t v = arcs_[a].to;
      const Colour c = visits_[v].colour;
      if (c == black || !usable(stateOf(v))) continue;
      const double through = d + arcs_[a].seconds;
      if (c == white) {
        discover(v, through, u);
        push(v);
      } else if (through < visits_[v].distance) {
        decrease(v, through, u);
      }
    }
    visits_[u].colour = black;
  }
  return finish(best);
}

}  // namespace trussmorph::agents
