// One run of a sweep: its pair planned once and shared by every run and thread, then simulated
// with the run's robots, policy, timing and seed, and, when the spec asks, its trace checked
// structurally. Every failure is a status, never an exception.
//   SweepInputs inputs(spec);                       // plans lazily, resolves timing variants now
//   RunOutcome o = executeRun(spec, run, inputs, tracesDir);   // o.status, o.sim, ...
#pragma once

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/hinge_timing.hpp"
#include "agents/summary.hpp"
#include "experiments/sweep/grid.hpp"
#include "experiments/sweep/spec.hpp"
#include "mechanics/parameters.hpp"
#include "planning/planner.hpp"

namespace trussmorph::experiments {

// ok: planned and simulated to completion. infeasible: the planner found no valid order.
// deadlock, livelock, violation: the simulator's statuses. input_error: a structure or timing
// file could not be read or is invalid. error: anything else that went wrong in this run.
enum class RunStatus { ok, infeasible, deadlock, livelock, violation, input_error, error };
std::string_view toString(RunStatus status);
std::optional<RunStatus> runStatusFromString(std::string_view name);

struct PlannedPair {
  std::optional<planning::Structure> source;  // absent when it could not be loaded
  std::optional<planning::Structure> target;
  std::optional<planning::PlanOutcome> outcome;  // absent when planning did not happen or threw
  RunStatus status = RunStatus::ok;              // ok or infeasible once planned
  std::string reason;
  double wallSeconds = 0;
};

struct ResolvedTiming {
  std::optional<agents::HingeTiming> timing;  // absent when the variant's file or values are bad
  std::string reason;
};

struct ResolvedStructural {
  std::optional<mechanics::MechanicsParams> params;  // absent when the file or values are bad
  std::string reason;
};

// What every run shares: each pair's plan (made on first use, thread-safe) and each timing variant.
class SweepInputs {
 public:
  explicit SweepInputs(const SweepSpec& spec);
  const PlannedPair& plan(std::size_t pair);
  const ResolvedTiming& timing(std::size_t variant) const { return timings_.at(variant); }
  // Resolved when the spec has a structural check.
  const std::optional<ResolvedStructural>& structural() const { return structural_; }

 private:
  const SweepSpec& spec_;
  std::vector<std::once_flag> once_;
  std::vector<PlannedPair> plans_;
  std::vector<ResolvedTiming> timings_;
  std::optional<ResolvedStructural> structural_;
};

// The structural check of a completed run's trace, robots' weights included.
struct StructuralOutcome {
  std::size_t steps = 0;       // the source and each detach and attach
  std::size_t mechanisms = 0;  // steps with a mechanism
  std::size_t overLimit = 0;   // steps with a utilisation above 1
  double maxUtilisation = 0;   // over the steps without a mechanism
};

struct RunOutcome {
  RunStatus status = RunStatus::ok;
  std::string reason;                 // one line; empty when ok
  const PlannedPair* plan = nullptr;  // always set by executeRun
  const ResolvedTiming* timing = nullptr;
  std::optional<agents::SimSummary> sim;  // set when the simulator ran
  std::optional<StructuralOutcome> structural;  // set when the spec asks for it and the run completed
  double simWallSeconds = 0;
};

// Writes the run's trace to tracesDir/run-NNNNNN.csv when tracesDir is not empty (throws
// OutputError when it cannot: an output problem ends the sweep).
RunOutcome executeRun(const SweepSpec& spec, const SweepRun& run, SweepInputs& inputs, const std::string& tracesDir);

// tracesDir/run-000042.csv
std::string tracePath(const std::string& tracesDir, std::size_t runId);

}  // namespace trussmorph::experiments
