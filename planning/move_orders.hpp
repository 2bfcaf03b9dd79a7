// The registry of move orders: {name, summary, factory} for each; the CLI's --order help text, its
// error messages and sweep-spec validation take the names and summaries from here.
//   const MoveOrderEntry* entry = findMoveOrder("paper");   // nullptr if unknown
//   PlanOutcome out = plan(source, target, PlanOptions{&defaultMatcher(), entry, std::nullopt});
#pragma once

#include <span>
#include <string_view>

#include "planning/move_order.hpp"

namespace trussmorph::planning {

// Every move order; the first is the default.
std::span<const MoveOrderEntry> moveOrders();
const MoveOrderEntry& defaultMoveOrder();
const MoveOrderEntry* findMoveOrder(std::string_view name);

}  // namespace trussmorph::planning
