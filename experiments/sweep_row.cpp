#include "experiments/sweep_row.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <type_traits>

#include "agents/robot.hpp"
#include "core/csv.hpp"
#include "experiments/version.hpp"

namespace trussmorph::experiments {

namespace {

constexpr std::size_t kActions = std::tuple_size_v<decltype(agents::SimSummary::actions)>;

std::string actionName(std::size_t i) { return std::string(agents::toString(static_cast<agents::Action>(i))); }

// The parameters by name as HingeTiming prints them (shortest round-trip numbers). agents/ has
// no per-key getter, so the INI text is the one place the values are exposed by name.
std::map<std::string, std::string> timingValues(const agents::HingeTiming& timing) {
  std::map<std::string, std::string> values;
  std::istringstream lines(agents::timingToIni(timing));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t equals = line.find(" = ");
    if (line.empty() || line[0] == '#' || equals == std::string::npos) continue;
    values[line.substr(0, equals)] = line.substr(equals + 3);
  }
  return values;
}

core::CsvRecord buildColumns() {
  core::CsvRecord c = {"run_id", "spec_id", "status", "reason", "pair", "source", "target", "source_name", "target_name",
                 "source_bars", "target_bars", "timing"};
  for (const agents::TimingKey& key : agents::timingKeys()) c.emplace_back(key.name);
  for (const char* name : {"policy", "robots", "replicate", "seed", "matcher", "kept", "moving", "matching_cost_hops",
                           "cost_hops", "queued", "leftover", "unbuilt", "placement_rotation_deg", "placement_dx",
                           "placement_dy", "plan_moves", "makespan_s", "end_s", "moves_done"}) {
    c.emplace_back(name);
  }
  for (std::size_t i = 0; i < kActions; ++i) {
    c.push_back("action_" + actionName(i) + "_count");
    c.push_back("action_" + actionName(i) + "_s");
  }
  for (const char* name : {"loaded_steps", "empty_steps", "loaded_hops", "wait_s", "mean_utilisation", "events",
                           "plan_wall_s", "sim_wall_s", "trussmorph_version"}) {
    c.emplace_back(name);
  }
  return c;
}

// Fields by column name, then laid out in header order; unnamed columns stay empty.
class RowBuilder {
 public:
  template <typename T>
  void set(const std::string& column, const T& value) {
    if constexpr (std::is_same_v<T, double>) {
      fields_[column] = core::csvDouble(value);
    } else if constexpr (std::is_arithmetic_v<T>) {
      fields_[column] = std::to_string(value);
    } else {
      fields_[column] = std::string(value);
    }
  }
  core::CsvRecord record() const {
    core::CsvRecord row;
    for (const std::string& column : runColumns()) {
      const auto it = fields_.find(column);
      row.push_back(it == fields_.end() ? std::string() : it->second);
    }
    return row;
  }

 private:
  std::map<std::string, std::string> fields_;
};

void setPlan(RowBuilder& row, const PlannedPair& planned) {
  if (planned.source) {
    row.set("source_name", planned.source->name);
    row.set("source_bars", planned.source->bars.size());
  }
  if (planned.target) {
    row.set("target_name", planned.target->name);
    row.set("target_bars", planned.target->bars.size());
  }
  if (!planned.outcome) return;
  row.set("plan_wall_s", planned.wallSeconds);
  const planning::Plan& plan = planned.outcome->plan;
  row.set("placement_rotation_deg", plan.placement.rotationDeg);
  row.set("placement_dx", plan.placement.dx);
  row.set("placement_dy", plan.placement.dy);
  if (planned.status != RunStatus::ok) return;
  const planning::PlanSummary& s = plan.summary;
  row.set("kept", s.kept);
  row.set("moving", s.moving);
  row.set("matching_cost_hops", s.matchingCost);
  row.set("cost_hops", s.cost);
  row.set("queued", s.queued);
  row.set("leftover", s.leftover);
  row.set("unbuilt", s.unbuilt);
  row.set("plan_moves", plan.moves.size());
}

void setSim(RowBuilder& row, const agents::SimSummary& s, bool completed, double wallSeconds) {
  if (completed) row.set("makespan_s", s.makespan);
  row.set("end_s", s.endTime);
  row.set("moves_done", s.movesDone);
  for (std::size_t i = 0; i < kActions; ++i) {
    row.set("action_" + actionName(i) + "_count", s.actions[i].count);
    row.set("action_" + actionName(i) + "_s", s.actions[i].seconds);
  }
  row.set("loaded_steps", s.loadedSteps);
  row.set("empty_steps", s.emptySteps);
  row.set("loaded_hops", s.loadedHops);
  row.set("wait_s", s.waitSeconds);
  if (!s.utilisation.empty()) {
    row.set("mean_utilisation",
            std::accumulate(s.utilisation.begin(), s.utilisation.end(), 0.0) / static_cast<double>(s.utilisation.size()));
  }
  row.set("events", s.events);
  row.set("sim_wall_s", wallSeconds);
}

}  // namespace

const core::CsvRecord& runColumns() {
  static const core::CsvRecord columns = buildColumns();
  return columns;
}

bool isWallTimeColumn(std::string_view column) { return column == "plan_wall_s" || column == "sim_wall_s"; }

core::CsvRecord runRow(const SweepSpec& spec, const std::string& specId, const SweepRun& run, const RunOutcome& outcome) {
  RowBuilder row;
  const SweepPair& pair = spec.pairs.at(run.pair);
  row.set("run_id", run.id);
  row.set("spec_id", specId);
  row.set("status", toString(outcome.status));
  row.set("reason", outcome.reason);
  row.set("pair", pair.name());
  row.set("source", pair.source);
  row.set("target", pair.target);
  row.set("timing", spec.timings.at(run.timing).name);
  if (outcome.timing && outcome.timing->timing) {
    for (const auto& [key, value] : timingValues(*outcome.timing->timing)) row.set(key, value);
  }
  row.set("policy", agents::toString(run.policy));
  row.set("robots", run.robots);
  row.set("replicate", run.replicate);
  row.set("seed", run.seed);
  row.set("matcher", planning::toString(spec.matcher));
  if (outcome.plan) setPlan(row, *outcome.plan);
  if (outcome.sim) setSim(row, *outcome.sim, outcome.status == RunStatus::ok, outcome.simWallSeconds);
  row.set("trussmorph_version", versionString());
  return row.record();
}

}  // namespace trussmorph::experiments
