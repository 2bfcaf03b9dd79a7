// The plan verifier: replays every move and reports the first violated invariant.
//   PlanCheck c = checkPlan(plan);
//   if (!c.ok) std::cerr << c.violation;     // names the move and the rule
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "planning/plan.hpp"

namespace trussmorph::planning {

struct PlanCheck {
  bool ok = true;
  std::string violation;            // empty when ok
  std::optional<std::size_t> move;  // index of the offending move, when a move is at fault
  PlanSummary observed;             // the summary the replay measured (matchingCost copied from the plan)
};

// Replays the moves and checks every invariant: elements, paths through present bars, the
// structure connected and grounded after every detach and attach, stored elements resting on the
// structure, and the end state. Does not look at plan.summary.
PlanCheck replayPlan(const Plan& plan);

// replayPlan, plus: the plan's summary equals the observed one and cost >= matching_cost.
PlanCheck checkPlan(const Plan& plan);

// readPlan, then checkPlan: DataError naming the file and the violation when the plan does not check.
Plan readCheckedPlan(const std::string& path);

}  // namespace trussmorph::planning
