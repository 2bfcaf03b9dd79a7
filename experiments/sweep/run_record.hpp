// One row of runs.csv as typed values, and the one table of its columns (docs/csv-columns.md): each
// column's name, unit, formatter and reader; the header, the rows and the reading back all come from it.
//   RunRecord r = runRecord(spec, specId(spec), run, outcome);   core::CsvRecord row = csvFields(r);
//   RunRecord back = readRunRecord(row, "runs.csv: record 3");   // csvFields(back) == row
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/robot.hpp"
#include "core/csv.hpp"
#include "experiments/sweep/grid.hpp"
#include "experiments/sweep/run.hpp"
#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

inline constexpr std::size_t kActionCount = static_cast<std::size_t>(agents::Action::wait) + 1;

// An empty optional (or string) is an empty field: the value does not exist for this run.
struct RunRecord {
  std::size_t runId = 0;
  std::string specId;
  RunStatus status = RunStatus::ok;
  std::string reason;
  std::string pair;
  std::string source;
  std::string target;
  std::string sourceName;
  std::string targetName;
  std::optional<std::size_t> sourceBars;
  std::optional<std::size_t> targetBars;
  std::string timing;
  std::vector<std::optional<double>> timingValues;  // in agents::timingKeys() order, one per key
  std::string policy;
  int robots = 0;
  int replicate = 0;
  std::uint64_t seed = 0;
  std::string matcher;
  std::optional<std::size_t> kept;
  std::optional<std::size_t> moving;
  std::optional<long> matchingCostHops;
  std::optional<long> costHops;
  std::optional<std::size_t> queued;
  std::optional<std::size_t> parked;
  std::optional<std::size_t> leftover;
  std::optional<std::size_t> unbuilt;
  std::optional<int> placementRotationDeg;
  std::optional<int> placementDx;
  std::optional<int> placementDy;
  std::optional<std::size_t> planMoves;
  std::optional<double> makespanS;
  std::optional<double> endS;
  std::optional<std::size_t> movesDone;
  std::optional<double> lowerBoundS;
  std::optional<double> criticalPathS;
  std::optional<double> efficiency;
  std::array<std::optional<std::size_t>, kActionCount> actionCount{};  // indexed by agents::Action
  std::array<std::optional<double>, kActionCount> actionSeconds{};
  std::optional<std::size_t> loadedSteps;
  std::optional<std::size_t> emptySteps;
  std::optional<std::size_t> loadedHops;
  std::optional<double> waitS;
  std::optional<double> meanUtilisation;
  std::optional<std::size_t> robotsCarrying;
  std::optional<std::uint64_t> events;
  std::string structuralModel;
  std::optional<std::size_t> structuralSteps;
  std::optional<std::size_t> structuralMechanismSteps;
  std::optional<std::size_t> structuralOverLimitSteps;
  std::optional<double> structuralMaxUtilisation;
  std::optional<double> planWallS;
  std::optional<double> simWallS;
  std::string version;

  RunRecord();
  bool operator==(const RunRecord&) const = default;
};

struct RunColumn {
  std::string name;
  std::string unit;       // empty when the value has none (docs: –)
  bool wallTime = false;  // measures this machine: differs between otherwise identical runs
  std::function<std::string(const RunRecord&)> format;
  // Sets the column's value from its field; throws DataError naming `where` and the column.
  std::function<void(RunRecord&, std::string_view field, const std::string& where)> read;
};

// run_id first, spec_id second; the timing parameter columns follow agents::timingKeys().
const std::vector<RunColumn>& runColumns();
// The column names, in order: the runs.csv header.
const core::CsvRecord& runHeader();
bool isWallTimeColumn(std::string_view column);

core::CsvRecord csvFields(const RunRecord& record);
// `fields` in header order; throws DataError naming `where`, the column and the field when a field
// does not read as its column's type or the count is wrong.
RunRecord readRunRecord(const core::CsvRecord& fields, const std::string& where);

RunRecord runRecord(const SweepSpec& spec, const std::string& specId, const SweepRun& run, const RunOutcome& outcome);

}  // namespace trussmorph::experiments
