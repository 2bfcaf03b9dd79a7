// A robot's itinerary: the primitive actions it will do, each timed from the pose the one
// before leaves it in (robot.hpp), and the bars and nodes they hold when, for the reservations.
//   ItineraryBuilder build(index, timing, structure);   Pose pose = *robot.pose;
//   Itinerary it{robot.id, build.routeOps(route, false, pose)};  build.taskOps(it.ops, task, pose);
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"
#include "agents/reservations.hpp"
#include "agents/robot.hpp"
#include "agents/route_planner.hpp"
#include "agents/task.hpp"
#include "planning/live_structure.hpp"

namespace trussmorph::agents {

// One primitive action queued for a robot, with the pose it leaves the robot in.
struct Op {
  Action action = Action::wait;
  std::optional<std::size_t> bar;      // the bar it concerns (index id)
  planning::Node node;                 // the hinge node (trace column a), or the store/retrieve node
  std::optional<std::size_t> element;
  double seconds = 0;
  std::optional<Pose> after;           // nullopt: the robot is in the depot afterwards
};

// A reservation slot an itinerary holds, between two op positions (position 2k: the start of op
// k, 2k + 1: its end; they differ when a wait is put between two ops): from position `open`
// (kHeld: held before the itinerary) to position `close` (kNever: held for good).
struct HoldSpan {
  static constexpr std::size_t kHeld = static_cast<std::size_t>(-1);
  static constexpr std::size_t kNever = static_cast<std::size_t>(-1);
  std::size_t slot = 0;
  std::size_t open = 0;
  std::size_t close = 0;
  static std::size_t startOf(std::size_t op) { return 2 * op; }
  static std::size_t endOf(std::size_t op) { return 2 * op + 1; }
};

// A timed itinerary for one robot: its actions from a start time t0 on, and the bars and nodes
// (reservation slots) it holds.
struct Itinerary {
  std::size_t robot = 0;
  std::vector<Op> ops;
  std::vector<Occupancy> holds;        // relative to t0, without the bar and node it stands on now
  std::vector<std::pair<std::size_t, double>> heldUntil;  // relative end of those holds, if they end
  double t0 = 0;
  double ready = 0;                    // absolute time it stands ready to start the move
  double end = 0;                      // absolute time its last op ends (set with inner waits)
};

class ItineraryBuilder {
 public:
  // `structure` is the live one: whether a bar is present decides whether a step onto it holds it.
  ItineraryBuilder(const BarIndex& index, const HingeTiming& timing, const planning::LiveStructure& structure)
      : index_(index), timing_(timing), structure_(structure) {}

  // Climbing on from the depot when `entering`, then the route; `pose` ends at the route's end.
  std::vector<Op> routeOps(const Route& route, bool entering, Pose& pose) const;
  // Task t from where `pose` stands ready for it: detach (or retrieve), carry, attach (or store).
  void taskOps(std::vector<Op>& ops, const Task& t, Pose& pose) const;
  // The release of the robot's last bar: it climbs down into the depot.
  void leaveOps(std::vector<Op>& ops, const Pose& pose) const;
  static double seconds(std::span<const Op> ops);

  // The reservation slot of a node: slots [0, bars) are the bars, then one per node.
  std::size_t nodeSlot(const planning::Node& node) const { return index_.size() + index_.nodeId(node); }
  std::size_t nodeSlot(const RouteState& s) const { return index_.size() + index_.endNode(s.bar, s.end); }
  // Task t's way as reservation slots: its element's bar (if it detaches one), its path's bars, then its path's nodes.
  std::vector<std::size_t> taskSlots(const Task& t) const;

  // The bars and nodes the itinerary's ops hold and when, relative to their start, into
  // it.holds and it.heldUntil. A bar: from the start of the step onto it while present (or the
  // climb onto it) to the end of its release; a detached bar and the bar the robot ends on are
  // held for good. A node: from the start of the first op with the hinge at it, or the end of the
  // translate onto it, to the start of the translate away from it or the end of the release that
  // leaves the structure (a translating hinge is at neither node: docs/simulator.md, robots'
  // bodies); the node the robot ends on is held for good. `held` are the bar and node slots the
  // robot stands on at the start.
  void timeHolds(Itinerary& it, std::span<const std::size_t> held) const;
  // The same holds by op position, in the order timeHolds() lists them (heldUntil's among them).
  std::vector<HoldSpan> holdSpans(std::span<const Op> ops, std::span<const std::size_t> held) const;

 private:
  void push(std::vector<Op>& ops, Action action, std::optional<std::size_t> bar, const planning::Node& node,
            std::optional<std::size_t> element, double seconds, std::optional<Pose> after) const;
  void aim(std::vector<Op>& ops, Pose& pose, std::size_t next, std::optional<std::size_t> element) const;
  void stepOnto(std::vector<Op>& ops, Pose& pose, std::size_t next, std::optional<std::size_t> element) const;
  void translate(std::vector<Op>& ops, Pose& pose, std::optional<std::size_t> element) const;

  const BarIndex& index_;
  const HingeTiming& timing_;
  const planning::LiveStructure& structure_;
};

}  // namespace trussmorph::agents
