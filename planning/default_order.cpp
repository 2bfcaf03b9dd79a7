// The default order (see move_orders.hpp): the paper's steps (paper_steps.hpp) while they can
// move something, a greedy step (greedy_steps.hpp) where they are stuck, then the paper's paths
// again; and, on small pairs or where that refuses, the greedy order on its own. The plan with the fewest hops plus queued moves wins (then the
// fewest moves, then the first).
#include <optional>
#include <tuple>
#include <variant>
#include <vector>

#include "planning/greedy_steps.hpp"
#include "planning/move_order.hpp"
#include "planning/paper_steps.hpp"

namespace trussmorph::planning {

std::unique_ptr<MoveOrder> makeGreedyOrder();  // greedy_order.cpp

namespace {

// The paper's steps while they move something; where they are stuck, one greedy step and the
// stale paths planned again. Where the paper order alone plans the pair, this is its plan.
OrderOutcome paperThenGreedy(const Structure& source, const Matching& matching,
                             const std::optional<mechanics::MechanicsChoice>& structural) {
  OrderState state(source, matching, structural);
  PaperSteps paper(state);
  GreedySteps greedy(state);
  OrderOutcome out;
  const std::size_t limit = 8 * state.elementCount() + 16;
  for (std::size_t step = 0; step < limit && !state.finished(); ++step) {
    if (!paper.advanceOne()) continue;
    const std::vector<char> bridge = state.bridges();
    if (!greedy.step(bridge)) {
      out.ok = false;
      out.reason = state.blockedReason(bridge);
      return out;
    }
    paper.replanStale();
  }
  if (!state.finished()) {
    out.ok = false;
    out.reason = "internal limit on ordering steps reached";
    return out;
  }
  out.moves = state.takeMoves();
  out.exchanges = paper.exchanges() + greedy.exchanges();
  return out;
}

// The greedy order alone is a candidate up to this many bars in source and target together: it
// re-examines every element at every step (quadratic); beyond, only where the other refuses.
constexpr std::size_t kGreedyCandidateBars = 2000;

// Hops travelled plus temporary stores (moves that retrieve an element), the order's objective.
long hopsPlusQueued(const OrderOutcome& o) {
  long total = 0;
  for (const Move& m : o.moves) total += static_cast<long>(m.hops()) + (std::holds_alternative<Node>(m.from) ? 1 : 0);
  return total;
}

class DefaultOrder final : public MoveOrder {
 public:
  OrderOutcome order(const Structure& source, const Matching& matching,
                     const std::optional<mechanics::MechanicsChoice>& structural) const override {
    const Matching stable = withStableLeftovers(source, matching);
    std::vector<OrderOutcome> candidates;
    candidates.push_back(paperThenGreedy(source, stable, structural));
    const bool small = source.bars.size() + matching.placed.bars.size() <= kGreedyCandidateBars;
    if (small || !candidates[0].ok) candidates.push_back(makeGreedyOrder()->order(source, matching, structural));
    const auto key = [](const OrderOutcome& o) { return std::tuple{!o.ok, hopsPlusQueued(o), o.moves.size()}; };
    OrderOutcome* best = &candidates[0];
    for (OrderOutcome& c : candidates) {
      if (key(c) < key(*best)) best = &c;
    }
    return std::move(*best);
  }
};

}  // namespace

std::unique_ptr<MoveOrder> makeDefaultOrder() { return std::make_unique<DefaultOrder>(); }

}  // namespace trussmorph::planning
