// The columns of runs.csv (docs/csv-columns.md) and one run's row: inputs, planner and simulator
// numbers, status and provenance, with an empty field wherever a value does not exist.
//   const CsvRecord& header = runColumns();
//   CsvRecord row = runRow(spec, specId(spec), run, outcome);   // same order as the header
#pragma once

#include <string>
#include <string_view>

#include "core/csv.hpp"
#include "experiments/sweep_grid.hpp"
#include "experiments/sweep_run.hpp"
#include "experiments/sweep_spec.hpp"

namespace trussmorph::experiments {

// run_id first, spec_id second; the timing parameter columns follow agents::timingKeys().
const core::CsvRecord& runColumns();

// Columns that measure this machine's wall time: they differ between otherwise identical runs.
bool isWallTimeColumn(std::string_view column);

core::CsvRecord runRow(const SweepSpec& spec, const std::string& specId, const SweepRun& run, const RunOutcome& outcome);

}  // namespace trussmorph::experiments
