// Algorithm 2, the move order: turns a matching into an executable list of moves that keeps the
// truss sound after every detach and attach; an object behind one interface, each in its own
// file, listed in move_orders.hpp.
//   OrderOutcome o = defaultMoveOrder().make()->order(source, matching);
//   if (o.ok) plan.moves = o.moves; else std::cerr << o.reason;
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "planning/matcher.hpp"
#include "planning/plan.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

struct OrderOutcome {
  bool ok = true;
  std::string reason;            // when !ok: why, naming the first blocking element
  std::vector<Move> moves;       // when ok
  std::size_t exchanges = 0;     // times two elements (or an element and an unowned target) swapped targets
};

class MoveOrder {
 public:
  virtual ~MoveOrder() = default;
  // The moves carrying out `matching` (elements that stay are not moved); every soundness
  // question goes to a LiveStructure (order_state.hpp). With `structural`, every state after a
  // detach, attach or store also stands under the structural rule (planning/structural_rule.hpp:
  // no mechanism, every bar within its limits), or the order is refused naming the first element
  // that cannot move without breaking it.
  virtual OrderOutcome order(const Structure& source, const Matching& matching,
                             const std::optional<mechanics::MechanicsChoice>& structural) const = 0;
};

// Temporary stores of an outcome (moves that retrieve an element), and its hops plus those: the
// cost in which the default order is never worse than the paper order.
long queuedMoves(const OrderOutcome& o);
long hopsPlusQueued(const OrderOutcome& o);

using MoveOrderEntry = core::RegistryEntry<std::unique_ptr<MoveOrder> (*)()>;

}  // namespace trussmorph::planning
