// Algorithm 2: turns a matching into an executable list of moves that keeps the truss connected
// and grounded after every detach and attach, exchanging targets and buffering at nodes as needed.
//   OrderOutcome o = orderMoves(source, matching);
//   if (o.ok) plan.moves = o.moves; else std::cerr << o.reason;
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/matcher.hpp"
#include "planning/plan.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

struct OrderOutcome {
  bool ok = true;
  std::string reason;            // when !ok: why, naming the first blocking element
  std::vector<Move> moves;       // when ok
};

// With `structural`, every state after a detach, attach or store also stands under the
// structural rule (planning/structural_rule.hpp: no mechanism, every bar within its limits), or
// the order is refused naming the first element that cannot move without breaking it.
OrderOutcome orderMoves(const Structure& source, const Matching& matching,
                        const std::optional<mechanics::MechanicsChoice>& structural = std::nullopt);

}  // namespace trussmorph::planning
