// The robot assigner: which robot takes a move, on which way, and when it can set off — the
// nearest robots by route estimate, each timed exactly against the reservations (a move's
// searches are kept while what they asked about answers the same); also the ways home and who
// stands in a move's way.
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
#include "agents/step_off.hpp"
#include "agents/task.hpp"
#include "planning/live_structure.hpp"

namespace trussmorph::agents {

class RobotAssigner {
 public:
  // Reads the run's state through these references; `seed` rotates ties between depot robots.
  // With `prune` false every search runs in full (the tests compare the pruned ones with that).
  RobotAssigner(const BarIndex& index, const HingeTiming& timing, const RoutePlanner& routes,
                const ItineraryBuilder& build, const planning::LiveStructure& structure,
                const Reservations& reservations, const std::vector<RobotState>& robots,
                const Assignment& assignment, std::uint64_t seed, bool prune = true);

  // How many nearest-robot searches ran afresh (not kept), how many of them stopped at what
  // could still beat the best candidate, and how many were not needed (every robot walled in).
  struct SearchCounts {
    std::size_t fresh = 0;
    std::size_t cut = 0;
    std::size_t walledIn = 0;
  };
  const SearchCounts& searchCounts() const { return counts_; }

  // The itinerary for task t of the robot, among the policy's number of candidates nearest by
  // route estimate, that stands ready to start it earliest (ties: the nearer); the candidates
  // after one that can set off at once are not tried. nullopt: no robot has a way to it. With
  // `stepOff`, a robot whose move ends on one of its ways (not counting t's own) goes on to the
  // nearest state off them, if it has a way there.
  std::optional<Itinerary> itineraryFor(const Task& t, double now, const StepOffWays* stepOff = nullptr) const;
  // How many robots are idle (anywhere), not benched and not claimed.
  std::size_t robotsAvailable() const;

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

  // Told when a bar has come or gone (the searches it keeps read which bars are present).
  void barChanged(std::size_t bar);
  // Told when task t has started: the searches kept for it go.
  void started(const Task& t);

 private:
  std::size_t tieKey(std::size_t robot) const;
  // The step-off of itineraryFor: route ops from `pose` (t's end) to the nearest state off the ways.
  void stepOffOps(Itinerary& it, const Task& t, const StepOffWays& ways, Pose& pose) const;
  bool pathOpenFor(const Task& t, const std::function<bool(const RobotState&)>& candidate) const;
  // The one rule behind taskOpen and pathOpenFor: the element's bar and the path's bars present,
  // and they and the path's nodes held for good by nobody, or only by robots `mayHold` accepts.
  template <class MayHold>
  bool clearFor(const Task& t, MayHold mayHold) const;
  const std::vector<std::size_t>& pathSlots(const Task& t) const;
  std::optional<Itinerary> withInnerWaits(const Itinerary& it, std::span<const std::size_t> held,
                                          std::optional<std::size_t> robot, double now, std::size_t readyOp) const;
  RouteState stateOf(const Pose& pose) const;
  bool open(std::size_t bar, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool nodeOpen(std::size_t slot, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool stateOpen(const RouteState& s, std::optional<std::size_t> robot, bool ignoreIdle) const;
  bool isEntry(const RouteState& s) const;
  std::vector<RouteState> workStates(const Task& t) const;
  bool usable(const RobotState& r) const;
  // The robot the way comes from (nullopt: the depot) and the way, ending where task t starts.
  using Approach = std::optional<std::pair<std::optional<std::size_t>, Route>>;
  // A robot as the searches last saw it, claims aside: idle on the structure and not benched
  // (`on`), and where.
  struct Seen {
    bool on = false;
    planning::Bar bar;
    planning::Node node;
    std::size_t barId = 0;
    std::size_t nodeId = 0;
  };
  // What a search asked about one state with a usable robot at its node or on its bar (vertex:
  // 2 * bar + end, as the route planner numbers states).
  struct Standing {
    std::size_t vertex = 0;
    std::optional<std::size_t> at;  // the robot at its node
    std::optional<std::size_t> on;  // the robot on its bar
    bool operator==(const Standing&) const = default;
  };
  // One nearest-robot search of a move (the c-th of its itineraryFor), kept for the move's next
  // itineraryFor: its key (the robots excluded, whether depot robots were wanted), its answer,
  // the slots (bars and nodes) whose state it read, the states it asked about and its answers
  // (usable or not, which usable robots stood there), the robots claimed then standing on those
  // slots, and the change counts then. It holds while every state it asked about on a slot that
  // has changed since (or where a robot's claim has) gets the same answers (docs/decisions.md,
  // route search kept per move).
  struct Memo {
    bool kept = false;  // a search has been kept
    std::vector<std::size_t> excluded;
    bool depot = false;
    Approach approach;
    std::vector<std::uint64_t> slots;   // a bit per slot (slot s: bit s % 64 of word s / 64)
    std::vector<std::uint64_t> asked;   // a bit per state asked about (as slots)
    std::vector<std::uint64_t> usable;  // a bit per state asked about and found usable
    std::vector<Standing> standing;     // the states asked about with a usable robot there
    std::vector<std::size_t> claimed;   // in id order
    std::uint64_t changes = 0;
    std::uint64_t reservationChanges = 0;
  };
  // Brings seen_ up to date with the robots (a robot that comes, goes or moves changes the
  // slots it leaves and enters) and lists the usable and the claimed ones.
  void look() const;
  void changed(std::size_t slot) const { changedAt_[slot] = ++changes_; }
  std::vector<std::size_t> claimedOn(std::span<const std::uint64_t> slots) const;
  bool holds(Memo& memo, const Task& t) const;
  // Whether every state on `slots` that the search kept in `memo` asked about gets its answers again.
  bool sameAnswers(const Memo& memo, const Task& t, std::span<const std::size_t> slots) const;
  // Fills idleOn_ and idleAt_ with the usable robots not in `excluded`; forget() empties them.
  void stand(std::span<const std::size_t> excluded) const;
  void forget() const;
  // The search's answers about state s for task t (idleOn_ and idleAt_ filled): whether a way may
  // pass or end there, and the robot at its node and on its bar.
  bool usableState(const Task& t, const RouteState& s) const;
  Standing standingAt(const RouteState& s) const;
  // nearestApproach's c-th search for task t, kept or fresh; a fresh one only for robots less
  // than `limit` seconds away by route estimate (nullopt beyond, and the search is not kept).
  Approach approachFor(const Task& t, std::size_t c, std::span<const std::size_t> excluded, bool depot,
                       double limit) const;
  // The search and whether it may be kept (not when `limit` cut it, or enclosed() made it needless).
  std::pair<Approach, bool> nearestApproach(const Task& t, std::span<const std::size_t> excluded, bool depot,
                                            Memo& memo, double limit) const;
  // Whether the robots (not in `excluded`, stand() done), at most kFewRobots of them, are all walled
  // in away from task t; false when that is not known.
  bool enclosed(const Task& t, std::span<const std::size_t> excluded) const;
  static constexpr std::size_t kFewRobots = 4;
  static constexpr double kWalledIn = 60;  // seconds of route estimate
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
  // The least fraction of its route estimate a robot's real approach takes: a translate takes at
  // least its estimate, a step at least its grip and release (the estimate adds a swing from
  // straight, at most to the hinge's least angle).
  double soonest_;
  bool prune_;
  mutable SearchCounts counts_;
  // scratch for stand(): the idle robot on each bar and at each node, empty between calls
  mutable std::vector<std::optional<std::size_t>> idleOn_;
  mutable std::vector<std::optional<std::size_t>> idleAt_;
  // what itineraryFor keeps between calls (look() and the memos)
  mutable std::vector<Seen> seen_;                  // per robot
  mutable std::vector<std::size_t> usable_;         // usable robots, in id order, as of look()
  mutable std::vector<std::size_t> claimed_;        // claimed robots on the structure, in id order
  mutable std::vector<std::uint64_t> changedAt_;    // per slot: changes_ when a robot or the bar last changed there
  mutable std::uint64_t changes_ = 0;
  mutable std::vector<std::vector<Memo>> memos_;    // per move, by search number
  mutable std::vector<std::vector<std::size_t>> pathSlots_;  // per move, once asked
  mutable std::vector<std::size_t> changedSlots_;  // scratch for holds()
};

}  // namespace trussmorph::agents
