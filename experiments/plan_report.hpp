// Human-readable plan summaries for stdout (one screen), shared by `plan`, `check` and `demo`.
//   printPlanSummary(std::cout, outcome.plan, &outcome.stats);
#pragma once

#include <ostream>

#include "planning/matcher.hpp"
#include "planning/plan.hpp"

namespace trussmorph::experiments {

// stats may be null (a plan read back from a file has none).
void printPlanSummary(std::ostream& out, const planning::Plan& plan, const planning::MatchStats* stats);

}  // namespace trussmorph::experiments
