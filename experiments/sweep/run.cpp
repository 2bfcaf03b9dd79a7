#include "experiments/sweep/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>

#include "agents/executor.hpp"
#include "agents/structural_loads.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "planning/structural_check.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CSV-friendly: one line.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

ResolvedTiming resolveTiming(const TimingVariant& variant) {
  ResolvedTiming resolved;
  try {
    agents::HingeTiming timing;
    if (!variant.file.empty()) timing = agents::timingFromIni(core::readTextFile(variant.file, agents::kMaxTimingFileBytes), variant.file);
    for (const auto& [key, value] : variant.set) setTimingValue(timing, key, value, "timing '" + variant.name + "'");
    resolved.timing = timing;
  } catch (const Error& e) {
    resolved.reason = oneLine(e.what());
  }
  return resolved;
}

ResolvedStructural resolveStructural(const StructuralSpec& spec) {
  ResolvedStructural resolved;
  try {
    mechanics::MechanicsParams params;
    if (!spec.file.empty()) params = mechanics::mechanicsFromIni(core::readTextFile(spec.file, mechanics::kMaxMechanicsFileBytes), spec.file);
    for (const auto& [key, value] : spec.set) mechanics::setMechanicsValue(params, key, value, "structural");
    resolved.params = params;
  } catch (const Error& e) {
    resolved.reason = oneLine(e.what());
  }
  return resolved;
}

PlannedPair planPair(const SweepPair& pair, const planning::MatcherEntry* matcher) {
  PlannedPair planned;
  try {
    planned.source = planning::loadStructure(pair.source);
    planned.target = planning::loadStructure(pair.target);
  } catch (const Error& e) {
    planned.status = RunStatus::input_error;
    planned.reason = oneLine(e.what());
    return planned;
  }
  try {
    const auto start = Clock::now();
    planned.outcome = planning::plan(*planned.source, *planned.target, planning::PlanOptions{matcher, &planning::defaultMoveOrder(), std::nullopt});
    planned.wallSeconds = secondsSince(start);
    if (planned.outcome->status != planning::PlanStatus::ok) {
      planned.status = RunStatus::infeasible;
      planned.reason = oneLine("no valid order: " + planned.outcome->reason);
    }
  } catch (const std::exception& e) {
    planned.outcome.reset();
    planned.status = RunStatus::error;
    planned.reason = oneLine(std::string("planner: ") + e.what());
  }
  return planned;
}

RunStatus fromSim(agents::SimStatus status) {
  switch (status) {
    case agents::SimStatus::completed: return RunStatus::ok;
    case agents::SimStatus::deadlock: return RunStatus::deadlock;
    case agents::SimStatus::livelock: return RunStatus::livelock;
    case agents::SimStatus::violation: return RunStatus::violation;
  }
  return RunStatus::error;
}

}  // namespace

std::string_view toString(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::infeasible: return "infeasible";
    case RunStatus::deadlock: return "deadlock";
    case RunStatus::livelock: return "livelock";
    case RunStatus::violation: return "violation";
    case RunStatus::input_error: return "input_error";
    case RunStatus::error: return "error";
  }
  return "error";
}

std::optional<RunStatus> runStatusFromString(std::string_view name) {
  for (RunStatus status : {RunStatus::ok, RunStatus::infeasible, RunStatus::deadlock, RunStatus::livelock,
                           RunStatus::violation, RunStatus::input_error, RunStatus::error}) {
    if (toString(status) == name) return status;
  }
  return std::nullopt;
}

SweepInputs::SweepInputs(const SweepSpec& spec) : spec_(spec), once_(spec.pairs.size()), plans_(spec.pairs.size()) {
  for (const TimingVariant& variant : spec.timings) timings_.push_back(resolveTiming(variant));
  if (spec.structural) structural_ = resolveStructural(*spec.structural);
}

const PlannedPair& SweepInputs::plan(std::size_t pair) {
  std::call_once(once_.at(pair), [&] { plans_[pair] = planPair(spec_.pairs[pair], spec_.matcher); });
  return plans_[pair];
}

std::string tracePath(const std::string& tracesDir, std::size_t runId) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06zu.csv", runId);
  return tracesDir + "/" + name;
}

RunOutcome executeRun(const SweepSpec& spec, const SweepRun& run, SweepInputs& inputs, const std::string& tracesDir) {
  RunOutcome outcome;
  outcome.plan = &inputs.plan(run.pair);
  outcome.timing = &inputs.timing(run.timing);
  if (outcome.plan->status != RunStatus::ok) {
    outcome.status = outcome.plan->status;
    outcome.reason = outcome.plan->reason;
    return outcome;
  }
  if (!outcome.timing->timing) {
    outcome.status = RunStatus::input_error;
    outcome.reason = outcome.timing->reason;
    return outcome;
  }
  if (inputs.structural() && !inputs.structural()->params) {
    outcome.status = RunStatus::input_error;
    outcome.reason = inputs.structural()->reason;
    return outcome;
  }
  agents::SimOptions options;
  options.robots = run.robots;
  options.policy = run.policy;
  options.timing = *outcome.timing->timing;
  options.seed = run.seed;
  options.check = spec.check;
  options.maxEvents = spec.maxEvents;
  const planning::Plan& plan = outcome.plan->outcome->plan;
  std::optional<agents::SimResult> result;
  try {
    const auto start = Clock::now();
    result = agents::simulate(plan, options);
    outcome.simWallSeconds = secondsSince(start);
  } catch (const std::exception& e) {
    outcome.status = RunStatus::error;
    outcome.reason = oneLine(std::string("simulator: ") + e.what());
    return outcome;
  }
  outcome.sim = agents::summarize(*result, options, plan.moves.size());
  outcome.status = fromSim(result->status);
  outcome.reason = oneLine(result->reason);
  if (spec.structural && outcome.status == RunStatus::ok) {
    try {
      const mechanics::MechanicsParams& params = *inputs.structural()->params;
      const planning::StructuralReport r = planning::checkStructural(
          plan, agents::traceChanges(plan, result->trace, params), params, spec.structural->model);
      outcome.structural = StructuralOutcome{r.steps.size(), r.mechanisms, r.overLimit, r.maxUtilisation};
    } catch (const std::exception& e) {
      outcome.status = RunStatus::error;
      outcome.reason = oneLine(std::string("structural check: ") + e.what());
    }
  }
  if (!tracesDir.empty()) core::writeFileAtomically(tracePath(tracesDir, run.id), agents::traceCsv(result->trace));
  return outcome;
}

}  // namespace trussmorph::experiments
