// The planner: optimal matching (Algorithm 1) plus a connectivity-preserving move order (Algorithm 2).
//   PlanOutcome out = plan(loadStructure("G1"), loadStructure("G2"), PlanOptions{});  // or {matcher, order, structural}
//   if (out.status == PlanStatus::ok) writePlan(out.plan, "plan.json");
#pragma once

#include <optional>
#include <string>

#include "planning/matchers.hpp"
#include "planning/move_orders.hpp"
#include "planning/plan.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

struct PlanOptions {
  const MatcherEntry* matcher = &defaultMatcher();  // never null: an entry of matchers()
  const MoveOrderEntry* order = &defaultMoveOrder();  // never null: an entry of moveOrders()
  // plan --structural: the order keeps every state standing under this mechanics (move_order.hpp)
  std::optional<mechanics::MechanicsChoice> structural;
};

enum class PlanStatus { ok, infeasible };

struct PlanOutcome {
  PlanStatus status = PlanStatus::ok;
  std::string reason;  // why no valid plan exists, naming the first blocking element; empty when ok
  Plan plan;           // complete when ok; on infeasible holds the source, target and placement only
  MatchStats stats;
};

// Both structures must be valid (see validate()); throws DataError otherwise.
PlanOutcome plan(const Structure& source, const Structure& target, const PlanOptions& options = {});

}  // namespace trussmorph::planning
