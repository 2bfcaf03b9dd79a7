// The executor: K hinge robots carry out a plan on the discrete-event engine, moving in plan
// order under a dispatch policy, on routes that lock their bars, checking the rules as it goes.
//   SimOptions o;  o.robots = 4;  o.policy = findDispatchPolicy("window");
//   SimResult r = simulate(plan, o);   // r.status, r.makespan, r.trace
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/dispatch_policies.hpp"
#include "agents/hinge_timing.hpp"
#include "agents/lower_bound.hpp"
#include "agents/start_positions.hpp"
#include "agents/trace.hpp"
#include "planning/plan.hpp"

namespace trussmorph::agents {

struct SimOptions {
  int robots = 1;
  const DispatchPolicyEntry* policy = &defaultDispatchPolicy();  // never null: an entry of dispatchPolicies()
  HingeTiming timing;
  std::uint64_t seed = 0;                 // start spread and ties between equally good robots
  std::optional<StartPositions> starts;   // default spread (defaultStartPositions) when absent
  bool check = true;                      // re-check the rules at every structural change
  std::uint64_t maxEvents = 0;            // hard cap on engine events; 0 = from the plan size
};

// completed: every move done. deadlock: nothing can progress (the reason names who waits for
// what). livelock: the event cap was hit. violation: the self-check found a broken rule.
enum class SimStatus { completed, deadlock, livelock, violation };
std::string_view toString(SimStatus status);

struct SimResult {
  SimStatus status = SimStatus::completed;
  std::string reason;           // empty when completed
  double makespan = 0;          // when the last element reached its destination
  double endTime = 0;           // when the last robot action ended (robots back in the depot)
  std::uint64_t events = 0;
  std::size_t movesDone = 0;
  Trace trace;                  // sorted by (t_start, robot), each robot's rows in order
  std::vector<planning::Bar> finalBars;  // sorted
  LowerBound bound;             // of the makespan of any run of the plan with these robots and timing
};

// Throws UsageError for robots < 1, DataError for a plan that fails planning::checkPlan, bad
// timing values or bad start positions.
SimResult simulate(const planning::Plan& plan, const SimOptions& options);

}  // namespace trussmorph::agents
