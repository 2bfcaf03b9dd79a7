// A dispatch policy: which plan moves may start while others are in flight, in which order the
// executor tries them, and how it picks their robots. Each policy is one file;
// dispatch_policies.hpp lists them.
//   std::unique_ptr<DispatchPolicy> policy = findDispatchPolicy("window")->make();
//   std::string why = policy->admission(move, pending, structure);   // "" = may start
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"
#include "planning/live_structure.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

// A move that is not finished: in flight, or not started although a later one is considered.
struct Pending {
  const Task* task = nullptr;
  bool started = false;
  bool detached = false;  // its element has left its source location
};

// What a policy sees of the run before it starts.
struct DispatchSetup {
  std::span<const Task> tasks;              // the plan's moves, in plan order
  const BarIndex* index = nullptr;
  const planning::LiveStructure* source = nullptr;  // the structure at the start
  const HingeTiming* timing = nullptr;
  std::size_t robots = 1;
};

// How the executor assigns robots for a policy.
struct Assignment {
  std::size_t candidates = 1;  // robots timed exactly per move, nearest by route estimate first
  bool waitless = false;       // start a move only when its robot can set off at once; else retry then
  bool evictForAll = false;    // send idle robots out of the way of every blocked move, not only the first
  bool innerWaits = false;     // robots may wait inside an itinerary (keeping their bar and node)
  bool takeFromWay = false;    // an idle robot on a move's path may take it (not only be sent home)
  bool byPriority = false;     // ask the offered moves in prioritize() order (the first unstarted one first), not plan order
  bool refusedYield = false;   // a refused offered move (but the first unstarted) is not pending for later ones
  bool stepOff = false;        // while more robots are free than moves ready, a robot whose move ends on the way of
                               // a move the free robots could take next steps off it (docs/simulator.md)
  std::size_t robotsUsed = 0;  // robots [0, robotsUsed) work; the others stay in (or go to) the depot
};

class DispatchPolicy {
 public:
  virtual ~DispatchPolicy() = default;

  // Called once before the run; returns how the executor assigns robots. The default: one
  // candidate (the nearest), whole itineraries booked ahead, every robot used.
  virtual Assignment prepare(const DispatchSetup& setup);

  // How many not-yet-started moves, from the first one on, the default offer() gives (at least 1).
  virtual std::size_t lookahead(std::size_t robots) const = 0;

  // The unstarted moves the executor tries now, in that order. The default: the first
  // lookahead(robots) unstarted moves in plan order from `first` (the first unstarted one).
  virtual std::vector<const Task*> offer(std::span<const Task> tasks, std::span<const char> started, std::size_t first,
                                         std::size_t robots) const;

  // Empty when `move` may start now; otherwise why not, naming the move it waits for.
  // `pending` holds every move in flight and every offered unstarted move asked before `move`
  // (with Assignment::refusedYield only the admitted ones and the first unstarted); it only grows
  // at its end between the calls of one dispatch attempt. `structure` is the present bars and
  // stored elements, one series per attempt (safeWithPending() keeps the pending moves in it).
  virtual std::string admission(const Task& move, std::span<const Pending> pending,
                                planning::RemovalSeries& structure) const = 0;

  // Sorts offered moves into the order they are asked and given robots (with Assignment::byPriority).
  virtual void prioritize(std::vector<const Task*>&) const {}

  // Told when a move has finished (its attach or store ended).
  virtual void finished(const Task&) {}

  // Whether the earlier moves `move` must wait for (sharing its element or a bar) have finished:
  // a move a free robot could take now, as Assignment::stepOff counts them. The default: true.
  virtual bool predecessorsDone(const Task&) const { return true; }
};

// The rule of the window and critical-path policies (docs/simulator.md): empty when `next` is
// independent of every pending move (no shared element; nobody removes or fills a bar location
// another travels over, removes or fills) and the structure stays connected and grounded under
// every order of the detaches and attaches of all pending moves and `next`; else why not.
std::string independentAndSafe(const Task& next, std::span<const Pending> pending, planning::RemovalSeries& structure);
// Its second half alone: the structure's part. `structure` keeps the pending moves it has not
// seen (those after its kept() first), so `pending` of successive calls with one series must
// begin with the moves of the calls before.
std::string safeWithPending(const Task& next, std::span<const Pending> pending, planning::RemovalSeries& structure);

}  // namespace trussmorph::agents
