#include "planning/order_steps.hpp"

#include <optional>
#include <string>
#include <vector>

namespace trussmorph::planning {

OrderOutcome runSteps(OrderState& state, const StepEngines& engines) {
  OrderOutcome out;
  const auto refuse = [&](std::string reason) {
    out.ok = false;
    out.reason = std::move(reason);
    return out;
  };
  const std::size_t limit = engines.stepsPerElement * state.elementCount() + 16;
  for (std::size_t step = 0; step < limit && !state.finished(); ++step) {
    if (engines.paper) {
      const std::optional<std::string> stuck = engines.paper->advanceOne();
      if (!stuck) continue;
      if (!engines.greedy) return refuse(*stuck);
    }
    const std::vector<char> bridge = state.bridges();
    if (!engines.greedy->step(bridge)) return refuse(state.blockedReason(bridge));
    if (engines.paper) engines.paper->replanStale();
  }
  if (!state.finished()) {
    return refuse(engines.greedy ? std::string("internal limit on ordering steps reached")
                                 : "paper order: no progress after " + std::to_string(limit) +
                                       " steps (exchanges without a move)");
  }
  out.moves = state.takeMoves();
  out.exchanges = (engines.paper ? engines.paper->exchanges() : 0) + (engines.greedy ? engines.greedy->exchanges() : 0);
  return out;
}

}  // namespace trussmorph::planning
