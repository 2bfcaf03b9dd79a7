// The one driver loop of the move orders over an OrderState: the paper's steps (paper_steps.hpp)
// while they move something, a greedy step (greedy_steps.hpp) where they are stuck, then the
// paper's stale paths planned again; either engine alone when the other is absent.
//   OrderState state(source, withStableLeftovers(source, matching), structural);  PaperSteps paper(state);
//   OrderOutcome out = runSteps(state, {.paper = &paper, .stepsPerElement = 4});
#pragma once

#include <cstddef>

#include "planning/greedy_steps.hpp"
#include "planning/move_order.hpp"
#include "planning/order_state.hpp"
#include "planning/paper_steps.hpp"

namespace trussmorph::planning {

struct StepEngines {
  PaperSteps* paper = nullptr;    // tried first at every step, when given
  GreedySteps* greedy = nullptr;  // where the paper's steps are stuck (or alone), when given
  // The loop gives up after stepsPerElement * elements + 16 steps (an exchange without a move is a step).
  std::size_t stepsPerElement = 4;
};

// Steps until every element is done: the moves and the exchanges of both engines; refused with
// the paper's reason when it alone is stuck, OrderState::blockedReason when the greedy step is,
// or at the step limit.
OrderOutcome runSteps(OrderState& state, const StepEngines& engines);

}  // namespace trussmorph::planning
