#include "experiments/sweep/run_record.hpp"

#include <charconv>
#include <cmath>
#include <concepts>
#include <numeric>
#include <system_error>

#include "agents/hinge_timing.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/parse_integer.hpp"
#include "core/version.hpp"

namespace trussmorph::experiments {

namespace {

// One field's text for each value type: integers in decimal, doubles in the shortest round-trip
// form, nothing for an absent value.
std::string text(const std::string& value) { return value; }
std::string text(double value) { return core::csvDouble(value); }
std::string text(std::integral auto value) { return std::to_string(value); }
std::string text(RunStatus value) { return std::string(toString(value)); }
template <typename T>
std::string text(const std::optional<T>& value) {
  return value ? text(*value) : std::string();
}

// The reverse of text(): parse(text(v)) == v, so a record read back writes the same bytes.
void parse(std::string_view field, std::string& value, const std::string&) { value = field; }
void parse(std::string_view field, double& value, const std::string& where) {
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, value);
  if (field.empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
    throw DataError(where + ": expected a finite number, got '" + core::excerpt(field) + "'");
  }
}
void parse(std::string_view field, std::integral auto& value, const std::string& where) {
  value = core::parseInteger<std::remove_reference_t<decltype(value)>, DataError>(field, where);
}
void parse(std::string_view field, RunStatus& value, const std::string& where) {
  const std::optional<RunStatus> status = runStatusFromString(field);
  if (!status) throw DataError(where + ": unknown status '" + core::excerpt(field) + "'");
  value = *status;
}
template <typename T>
void parse(std::string_view field, std::optional<T>& value, const std::string& where) {
  if (field.empty()) {
    value.reset();
    return;
  }
  T parsed{};
  parse(field, parsed, where);
  value = parsed;
}

// A column of the value `get(record)` (a reference into the record, const or not).
template <typename Get>
RunColumn column(std::string name, std::string unit, Get get, bool wallTime = false) {
  return {std::move(name), std::move(unit), wallTime, [get](const RunRecord& r) { return text(get(r)); },
          [get](RunRecord& r, std::string_view field, const std::string& where) { parse(field, get(r), where); }};
}

void append(std::vector<RunColumn>& to, std::vector<RunColumn> more) {
  for (RunColumn& c : more) to.push_back(std::move(c));
}

std::string actionName(std::size_t i) { return std::string(agents::toString(static_cast<agents::Action>(i))); }

std::vector<RunColumn> buildColumns() {
  std::vector<RunColumn> c = {
      column("run_id", "", [](auto& r) -> auto& { return r.runId; }),
      column("spec_id", "", [](auto& r) -> auto& { return r.specId; }),
      column("status", "", [](auto& r) -> auto& { return r.status; }),
      column("reason", "", [](auto& r) -> auto& { return r.reason; }),
      column("pair", "", [](auto& r) -> auto& { return r.pair; }),
      column("source", "", [](auto& r) -> auto& { return r.source; }),
      column("target", "", [](auto& r) -> auto& { return r.target; }),
      column("source_name", "", [](auto& r) -> auto& { return r.sourceName; }),
      column("target_name", "", [](auto& r) -> auto& { return r.targetName; }),
      column("source_bars", "bars", [](auto& r) -> auto& { return r.sourceBars; }),
      column("target_bars", "bars", [](auto& r) -> auto& { return r.targetBars; }),
      column("timing", "", [](auto& r) -> auto& { return r.timing; }),
  };
  const std::vector<agents::TimingKey>& keys = agents::timingKeys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    c.push_back(column(std::string(keys[k].name), std::string(keys[k].unit),
                       [k](auto& r) -> auto& { return r.timingValues.at(k); }));
  }
  append(c, {
                column("policy", "", [](auto& r) -> auto& { return r.policy; }),
                column("robots", "robots", [](auto& r) -> auto& { return r.robots; }),
                column("replicate", "", [](auto& r) -> auto& { return r.replicate; }),
                column("seed", "", [](auto& r) -> auto& { return r.seed; }),
                column("matcher", "", [](auto& r) -> auto& { return r.matcher; }),
                column("kept", "elements", [](auto& r) -> auto& { return r.kept; }),
                column("moving", "elements", [](auto& r) -> auto& { return r.moving; }),
                column("matching_cost_hops", "hops", [](auto& r) -> auto& { return r.matchingCostHops; }),
                column("cost_hops", "hops", [](auto& r) -> auto& { return r.costHops; }),
                column("queued", "moves", [](auto& r) -> auto& { return r.queued; }),
                column("parked", "elements", [](auto& r) -> auto& { return r.parked; }),
                column("leftover", "elements", [](auto& r) -> auto& { return r.leftover; }),
                column("unbuilt", "bars", [](auto& r) -> auto& { return r.unbuilt; }),
                column("placement_rotation_deg", "degrees", [](auto& r) -> auto& { return r.placementRotationDeg; }),
                column("placement_dx", "lattice units", [](auto& r) -> auto& { return r.placementDx; }),
                column("placement_dy", "lattice units", [](auto& r) -> auto& { return r.placementDy; }),
                column("plan_moves", "moves", [](auto& r) -> auto& { return r.planMoves; }),
                column("makespan_s", "s", [](auto& r) -> auto& { return r.makespanS; }),
                column("end_s", "s", [](auto& r) -> auto& { return r.endS; }),
                column("moves_done", "moves", [](auto& r) -> auto& { return r.movesDone; }),
                column("lower_bound_s", "s", [](auto& r) -> auto& { return r.lowerBoundS; }),
                column("critical_path_s", "s", [](auto& r) -> auto& { return r.criticalPathS; }),
                column("efficiency", "1", [](auto& r) -> auto& { return r.efficiency; }),
            });
  for (std::size_t a = 0; a < kActionCount; ++a) {
    c.push_back(column("action_" + actionName(a) + "_count", "actions", [a](auto& r) -> auto& { return r.actionCount[a]; }));
    c.push_back(column("action_" + actionName(a) + "_s", "s", [a](auto& r) -> auto& { return r.actionSeconds[a]; }));
  }
  append(c, {
                column("loaded_steps", "steps", [](auto& r) -> auto& { return r.loadedSteps; }),
                column("empty_steps", "steps", [](auto& r) -> auto& { return r.emptySteps; }),
                column("loaded_hops", "hops", [](auto& r) -> auto& { return r.loadedHops; }),
                column("wait_s", "s", [](auto& r) -> auto& { return r.waitS; }),
                column("mean_utilisation", "1", [](auto& r) -> auto& { return r.meanUtilisation; }),
                column("robots_carrying", "robots", [](auto& r) -> auto& { return r.robotsCarrying; }),
                column("events", "events", [](auto& r) -> auto& { return r.events; }),
                column("structural_model", "", [](auto& r) -> auto& { return r.structuralModel; }),
                column("structural_steps", "steps", [](auto& r) -> auto& { return r.structuralSteps; }),
                column("structural_mechanism_steps", "steps", [](auto& r) -> auto& { return r.structuralMechanismSteps; }),
                column("structural_over_limit_steps", "steps", [](auto& r) -> auto& { return r.structuralOverLimitSteps; }),
                column("structural_max_utilisation", "1", [](auto& r) -> auto& { return r.structuralMaxUtilisation; }),
                column("plan_wall_s", "s", [](auto& r) -> auto& { return r.planWallS; }, true),
                column("sim_wall_s", "s", [](auto& r) -> auto& { return r.simWallS; }, true),
                column("trussmorph_version", "", [](auto& r) -> auto& { return r.version; }),
            });
  return c;
}

void setPlan(RunRecord& r, const PlannedPair& planned) {
  if (planned.source) {
    r.sourceName = planned.source->name;
    r.sourceBars = planned.source->bars.size();
  }
  if (planned.target) {
    r.targetName = planned.target->name;
    r.targetBars = planned.target->bars.size();
  }
  if (!planned.outcome) return;
  r.planWallS = planned.wallSeconds;
  const planning::Plan& plan = planned.outcome->plan;
  r.placementRotationDeg = plan.placement.rotationDeg;
  r.placementDx = plan.placement.dx;
  r.placementDy = plan.placement.dy;
  if (planned.status != RunStatus::ok) return;
  const planning::PlanSummary& s = plan.summary;
  r.kept = s.kept;
  r.moving = s.moving;
  r.matchingCostHops = s.matchingCost;
  r.costHops = s.cost;
  r.queued = s.queued;
  r.parked = s.parked;
  r.leftover = s.leftover;
  r.unbuilt = s.unbuilt;
  r.planMoves = plan.moves.size();
}

void setSim(RunRecord& r, const agents::SimSummary& s, bool completed, double wallSeconds) {
  static_assert(std::tuple_size_v<decltype(s.actions)> == kActionCount);
  if (completed) r.makespanS = s.makespan;
  r.endS = s.endTime;
  r.movesDone = s.movesDone;
  r.lowerBoundS = s.bound.seconds;
  r.criticalPathS = s.bound.criticalPath;
  r.efficiency = s.efficiency;
  for (std::size_t i = 0; i < kActionCount; ++i) {
    r.actionCount[i] = s.actions[i].count;
    r.actionSeconds[i] = s.actions[i].seconds;
  }
  r.loadedSteps = s.loadedSteps;
  r.emptySteps = s.emptySteps;
  r.loadedHops = s.loadedHops;
  r.waitS = s.waitSeconds;
  if (!s.utilisation.empty()) {
    r.meanUtilisation =
        std::accumulate(s.utilisation.begin(), s.utilisation.end(), 0.0) / static_cast<double>(s.utilisation.size());
  }
  r.robotsCarrying = s.robotsCarrying;
  r.events = s.events;
  r.simWallS = wallSeconds;
}

}  // namespace

RunRecord::RunRecord() : timingValues(agents::timingKeys().size()) {}

const std::vector<RunColumn>& runColumns() {
  static const std::vector<RunColumn> columns = buildColumns();
  return columns;
}

const core::CsvRecord& runHeader() {
  static const core::CsvRecord header = [] {
    core::CsvRecord names;
    for (const RunColumn& c : runColumns()) names.push_back(c.name);
    return names;
  }();
  return header;
}

bool isWallTimeColumn(std::string_view column) {
  for (const RunColumn& c : runColumns()) {
    if (c.name == column) return c.wallTime;
  }
  return false;
}

core::CsvRecord csvFields(const RunRecord& record) {
  core::CsvRecord fields;
  for (const RunColumn& c : runColumns()) fields.push_back(c.format(record));
  return fields;
}

RunRecord readRunRecord(const core::CsvRecord& fields, const std::string& where) {
  const std::vector<RunColumn>& columns = runColumns();
  if (fields.size() != columns.size()) {
    throw DataError(where + ": " + std::to_string(fields.size()) + " fields, expected " + std::to_string(columns.size()));
  }
  RunRecord record;
  for (std::size_t i = 0; i < columns.size(); ++i) columns[i].read(record, fields[i], where + ": " + columns[i].name);
  return record;
}

RunRecord runRecord(const SweepSpec& spec, const std::string& specId, const SweepRun& run, const RunOutcome& outcome) {
  RunRecord r;
  const SweepPair& pair = spec.pairs.at(run.pair);
  r.runId = run.id;
  r.specId = specId;
  r.status = outcome.status;
  r.reason = outcome.reason;
  r.pair = pair.name();
  r.source = pair.source;
  r.target = pair.target;
  r.timing = spec.timings.at(run.timing).name;
  if (outcome.timing && outcome.timing->timing) {
    const std::vector<agents::TimingKey>& keys = agents::timingKeys();
    for (std::size_t k = 0; k < keys.size(); ++k) r.timingValues[k] = outcome.timing->timing->value(keys[k].name);
  }
  r.policy = run.policy->name;
  r.robots = run.robots;
  r.replicate = run.replicate;
  r.seed = run.seed;
  r.matcher = spec.matcher->name;
  if (outcome.plan) setPlan(r, *outcome.plan);
  if (outcome.sim) setSim(r, *outcome.sim, outcome.status == RunStatus::ok, outcome.simWallSeconds);
  if (spec.structural) r.structuralModel = mechanics::toString(spec.structural->model);
  if (outcome.structural) {
    r.structuralSteps = outcome.structural->steps;
    r.structuralMechanismSteps = outcome.structural->mechanisms;
    r.structuralOverLimitSteps = outcome.structural->overLimit;
    r.structuralMaxUtilisation = outcome.structural->maxUtilisation;
  }
  r.version = core::versionString();
  return r;
}

}  // namespace trussmorph::experiments
