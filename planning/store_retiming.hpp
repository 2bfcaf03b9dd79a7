// Taking the temporary stores out of a plan by re-timing them, a candidate of the default order:
// an element stored on its way and retrieved later instead stays on its bar until it is
// retrieved, and then goes straight to where the retrieval took it. Each store is tried in turn
// and kept out when the whole plan, replayed through an OrderState (every move's path a shortest
// one over the bars present then, every detach, attach and store asked there), still stands with
// no more hops plus queued moves. Then (without a structural rule) each step is shifted up to 6 places where that saves hops.
//   OrderOutcome first = ...;  // a plan of `matching`
//   OrderOutcome fewer = retimeStores(source, matching, std::nullopt, first);  // first when none comes out
#pragma once

#include <optional>

#include "planning/matcher.hpp"
#include "planning/move_order.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

// `plan` must be an ok outcome carrying out `matching` from `source`; returns it when nothing
// could be re-timed.
OrderOutcome retimeStores(const Structure& source, const Matching& matching,
                          const std::optional<mechanics::MechanicsChoice>& structural, const OrderOutcome& plan);

}  // namespace trussmorph::planning
