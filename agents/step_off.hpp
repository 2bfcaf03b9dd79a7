// The step-off (Assignment::stepOff): where a robot that has just finished a move should not stay
// — the bars and nodes of the moves the free robots could take next, counted per reservation slot.
//   StepOffWays ways(index.size() + index.nodeCount());   ways.set(firstMoves, build);
//   if (ways.onOtherWay(slot, mySlots)) ...   // ending there would stand in another move's way
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "agents/itinerary.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

class StepOffWays {
 public:
  explicit StepOffWays(std::size_t slots) : count_(slots, 0) {}

  // The ways of `moves` (each its element's bar and its path's bars and nodes), replacing the
  // last ones; costs the slots set then and now, not all of them.
  void set(std::span<const Task* const> moves, const ItineraryBuilder& build);

  // The slots of task t that count in these ways: all of them if t is one of the moves, else none.
  std::vector<std::size_t> own(const Task& t, const ItineraryBuilder& build) const;
  // Whether `slot` lies on the way of one of the moves, not counting the slots `own` (own()).
  bool onOtherWay(std::size_t slot, std::span<const std::size_t> own) const;

 private:
  std::vector<unsigned> count_;
  std::vector<std::size_t> touched_;
  std::vector<const Task*> moves_;
};

}  // namespace trussmorph::agents
