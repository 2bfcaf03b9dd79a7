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
  std::string violation;              // empty when ok
  std::optional<std::size_t> move;    // index of the offending move, when a move is at fault
};

PlanCheck checkPlan(const Plan& plan);

}  // namespace trussmorph::planning
