// The trace checker: replays a simulation trace against its plan, re-deriving the structure,
// every robot's grips, position, pose and pod, and reports the first broken rule (docs/simulator.md).
//   TraceCheck c = checkTrace(readTraceFile("trace.csv"), readPlan("plan.json"), HingeTiming{});
//   if (!c.ok) std::cerr << c.violation;   // names the CSV line and the rule
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "agents/hinge_timing.hpp"
#include "agents/trace.hpp"
#include "planning/plan.hpp"

namespace trussmorph::agents {

struct TraceCheck {
  bool ok = true;
  std::string violation;            // empty when ok
  std::optional<std::size_t> row;   // index into the trace of the offending row, when one is at fault
  std::size_t robots = 0;
  std::size_t loadedHops = 0;       // translates while carrying: element hops
  double makespan = 0;              // end of the last attach or store
};

// `timing`: the model the trace was simulated with; every row's duration is checked against it
// and the robot's pose, and at most node_capacity robot hinges may be at a node at a time.
// Without it (nullopt) neither is checked.
TraceCheck checkTrace(const Trace& trace, const planning::Plan& plan, const std::optional<HingeTiming>& timing);

}  // namespace trussmorph::agents
