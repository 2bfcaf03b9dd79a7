// The robot assigner: which robot takes a move, on which way, and when it can set off — the
// nearest robots by route estimate, each timed exactly against the reservations; also the ways
// home and who stands in a move's way.
//   RobotAssigner assign(index, timing, routes, build, structure, reservations, robots, assignment, seed);
//   if (auto it = assign.itineraryFor(task, now)) ...   // it->robot, it->t0, it->ops
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/dispatch_policy.hpp"
#include "agents/fleet.hpp"
#include "agents/hinge_timing.hpp"
#include "agents/itinerary.hpp"
#include "agents/reservations.hpp"
#include "agents/route_planner.hpp"
#include "agents/task.hpp"
#include "planning/live_structure.hpp"

namespace trussmorph::agents {

class RobotAssigner {
 public:
  // Reads the run's state through these references; `seed` rotates ties between depot robots.
  RobotAssigner(const BarIndex& index, const HingeTiming& timing, const RoutePlanner& routes,
                const ItineraryBuilder& build, const planning::LiveStructure& structure,
                const Reservations& reservations, const std::vector<RobotState>& robots,
                const Assignment& assignment, std::uint64_t seed);

  // The itinerary for task t of the robot, among the policy's number of candidates nearest by
  // route estimate, that stands ready to start it earliest (ties: the nearer); the candidates
  // after one that can set off at once are not tried. nullopt: no robot has a way to it.
  std::optional<Itinerary> itineraryFor(const Task& t, double now) const;

  // Times the itinerary (ops already in it) for `robot` (nullopt: from the depot) from `now`,
  // it.ready at the start of op `readyOp`; false when an open-ended hold is in the way. As a
  // whole (one wait before it), or, with Assignment::innerWaits, op by op with waits inside
  // (withInnerWaits) when that ends sooner.
  bool schedule(Itinerary& it, std::optional<std::size_t> robot, double now, std::size_t readyOp = 0) const;

  // Whether the element's bar and the path's bars and nodes are free for a robot to take task t
  // (with `ignoreIdle`, idle robots do not count: they can be sent home).
  bool taskOpen(const Task& t, bool ignoreIdle) const;
  // The way from the depot to task t counting idle robots as gone: who would have to leave.
  std::optional<Route> approachIgnoringIdle(const Task& t) const;
  // The way from the robot down to a ground entry (with `ignoreIdle`, through idle robots).
  std::optional<Route> homeRoute(const RobotState& r, bool ignoreIdle) const;

  bool idle(std::size_t robot) const;  // idle on the structure
  bool robotAvailable() const;         // idle (anywhere), not benched and not claimed

 private:
  std::size_t tieKey(std::size_t robot) const;
  bool pathOpenFor(const Task& t, const std::function<bool(const RobotState&)>& candidate) const;
  // The one rule behind taskOpen and pathOpenFor: the element's bar open (idle holders aside with
  // `ignoreIdleOnElement`), the path's bars present, and its bars and nodes held for good by
  // nobody, or only by robots `mayHold` accepts.
  template <class MayHold>
  bool clearFor(const Task& t, bool ignoreIdleOnElement, MayHold mayHold) const;
  std::optional<Itinerary> withInnerWaits(const Itinerary& it, std::span<const std::size_t> held,
                                          std::optional<std::size_t> robot, double now, std::size_t readyOp) const;
  RouteState stateOf(const Pose& pose) const;
  bool open(std::size_t bar, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool nodeOpen(std::size_t slot, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool stateOpen(const RouteState& s, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool isEntry(const RouteState& s) const;
  std::vector<RouteState> workStates(const Task& t) const;
  bool usable(const RobotState& r) const;
  std::optional<std::pair<std::optional<std::size_t>, Route>> nearestApproach(const Task& t,
                                                                              std::span<const std::size_t> excluded,
                                                                              bool depot) const;
  std::optional<std::size_t> firstInDepot() const;

  const BarIndex& index_;
  const HingeTiming& timing_;
  const RoutePlanner& routes_;
  const ItineraryBuilder& build_;
  const planning::LiveStructure& structure_;
  const Reservations& reservations_;
  const std::vector<RobotState>& robots_;
  const Assignment& assignment_;
  std::uint64_t seed_;
  // scratch for nearestApproach: the idle robot on each bar and at each node, empty between calls
  mutable std::vector<std::optional<std::size_t>> idleOn_;
  mutable std::vector<std::optional<std::size_t>> idleAt_;
};

}  // namespace trussmorph::agents
