// A store-free move order found by search, the default order's candidate on small pairs: every
// element that must move goes once, straight to an open target of its type (targets exchanged
// among same-type elements as needed), along a shortest path over the present bars; no element
// is ever stored. A layered beam over the states (which elements have left, which targets are
// built), each ranked by the hops so far plus the optimal assignment of the elements left to the
// open targets by union-graph distance (a lower bound on what is left), widened until a plan
// reaches the root's bound, or no state was dropped (then it is the optimum of store-free single
// moves), or the budget is spent. Soundness is LiveStructure's, the moves are replayed through
// an OrderState.
//   StoreFreeResult r = searchStoreFree(source, withStableLeftovers(source, matching), std::nullopt);
//   if (r.outcome.ok) use(r.outcome.moves);   // r.lowerBound <= its hops; r.proven: no better one
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "planning/matcher.hpp"
#include "planning/move_order.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

struct StoreFreeLimits {
  // Beam widths tried in turn (each a full search from the start).
  std::vector<std::size_t> widths{1, 4, 16, 64};
  // A beam whose every state ends in a dead end is run again this many times at its width, the
  // elements left stuck ranked as more urgent (each time they are stuck, as one hop more).
  std::size_t restarts = 16;
  // The whole search stops after this many element expansions (an element looked at in a state:
  // one detach question and one breadth-first search over the present bars).
  std::size_t budget = 60'000;
  // Only plans of at most this many hops are looked for (a caller's best so far): states that
  // cannot end within it are pruned from the start.
  long atMost = std::numeric_limits<long>::max() - 1;
};

struct StoreFreeResult {
  OrderOutcome outcome;  // ok with the cheapest store-free plan found, else why none was
  long lowerBound = 0;   // the root's bound: no store-free plan of single moves travels fewer hops
  bool proven = false;   // ok, and no store-free plan of single moves travels fewer hops than it
  std::size_t expansions = 0;
};

StoreFreeResult searchStoreFree(const Structure& source, const Matching& matching,
                                const std::optional<mechanics::MechanicsChoice>& structural,
                                const StoreFreeLimits& limits = {});

}  // namespace trussmorph::planning
