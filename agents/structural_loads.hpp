// The structural changes of a simulation trace, in trace order, each with the robots' loads at
// that moment: every robot's mass at its hinge node, and the element it carries on it.
//   auto changes = traceChanges(plan, trace, params);
//   StructuralReport r = planning::checkStructural(plan, changes, params, model);
#pragma once

#include <vector>

#include "agents/trace.hpp"
#include "mechanics/parameters.hpp"
#include "planning/plan.hpp"
#include "planning/structural_check.hpp"

namespace trussmorph::agents {

// Throws DataError when the trace's detach/attach/store/retrieve rows do not follow the plan's
// moves per element (run check-trace for the full rule set).
std::vector<planning::StructuralChange> traceChanges(const planning::Plan& plan, const Trace& trace,
                                                     const mechanics::MechanicsParams& params);

}  // namespace trussmorph::agents
