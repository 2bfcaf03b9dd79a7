// The default order (see move_orders.hpp): the paper's steps (paper_steps.hpp) while they can
// move something, a greedy step (greedy_steps.hpp) where they are stuck, then the paper's paths
// again; on small pairs also that plan with its stores re-timed (store_retiming.hpp) and the
// store-free search (store_free_search.hpp), and on pairs up to 2,000 bars or where the first
// refuses, the greedy order on its own. Among the plans with no more hops plus
// queued moves than the first (where it plans), the fewest queued moves win, then the fewest hops
// plus queued moves, then the fewest moves, then the first.
#include <algorithm>
#include <limits>
#include <optional>
#include <tuple>
#include <variant>
#include <vector>

#include "planning/greedy_steps.hpp"
#include "planning/log.hpp"
#include "planning/move_order.hpp"
#include "planning/order_steps.hpp"
#include "planning/paper_steps.hpp"
#include "planning/store_free_search.hpp"
#include "planning/store_retiming.hpp"

namespace trussmorph::planning {

std::unique_ptr<MoveOrder> makeGreedyOrder();  // greedy_order.cpp

namespace {

// The paper's steps while they move something; where they are stuck, one greedy step and the
// stale paths planned again (order_steps.hpp). Where the paper order alone plans the pair, this is
// its plan.
OrderOutcome paperThenGreedy(const Structure& source, const Matching& matching,
                             const std::optional<mechanics::MechanicsChoice>& structural) {
  OrderState state(source, matching, structural);
  PaperSteps paper(state);
  GreedySteps greedy(state);
  return runSteps(state, {.paper = &paper, .greedy = &greedy, .stepsPerElement = 8});
}

// The greedy order alone is a candidate up to this many bars in source and target together: it
// re-examines every element at every step (quadratic); beyond, only where the other refuses.
constexpr std::size_t kGreedyCandidateBars = 2000;

// The first candidate with its stores re-timed (store_retiming.hpp) and the store-free search are
// candidates up to this many bars in source and target together: the one replays the whole plan
// per try, the other runs a breadth-first search per element per state (StoreFreeLimits bounds
// how many).
constexpr std::size_t kSearchCandidateBars = 400;

// The search's limits: under a structural rule every question it asks ends with an analysis, so
// a narrower beam and a tenth of the budget.
StoreFreeLimits searchLimits(const std::optional<mechanics::MechanicsChoice>& structural) {
  if (!structural) return {};
  return {.widths = {1, 4}, .restarts = 4, .budget = 6'000};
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
    if (source.bars.size() + matching.placed.bars.size() <= kSearchCandidateBars) {
      if (candidates[0].ok) candidates.push_back(retimeStores(source, stable, structural, candidates[0]));
      // A store-free plan at the matching's cost cannot be beaten (and a tie goes to the earlier).
      const OrderOutcome& last = candidates.back();
      if (!last.ok || queuedMoves(last) > 0 || hopsPlusQueued(last) > matching.cost) {
        // The search's plan wins only within the first's hops plus queued moves, and against a
        // store-free candidate only with at most its hops: it looks for no other.
        StoreFreeLimits limits = searchLimits(structural);
        if (candidates[0].ok) limits.atMost = hopsPlusQueued(candidates[0]);
        for (const OrderOutcome& c : candidates) {
          if (c.ok && queuedMoves(c) == 0) limits.atMost = std::min(limits.atMost, hopsPlusQueued(c));
        }
        candidates.push_back(searchStoreFree(source, stable, structural, limits).outcome);
      }
    }
    // The first plans what the paper order plans as the paper order does: within its hops plus
    // queued moves, fewer stores first.
    const long bound = candidates[0].ok ? hopsPlusQueued(candidates[0]) : std::numeric_limits<long>::max();
    const auto key = [&](const OrderOutcome& o) {
      return std::tuple{!o.ok, hopsPlusQueued(o) > bound, queuedMoves(o), hopsPlusQueued(o), o.moves.size()};
    };
    for (const OrderOutcome& c : candidates) {
      planningLog().debug("default order candidate: {}, {} hops plus queued, {} queued", c.ok ? "ok" : c.reason,
                          hopsPlusQueued(c), queuedMoves(c));
    }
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
