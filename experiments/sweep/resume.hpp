// Resuming a sweep: the rows already written (final CSV and CSV.partial, in any order), kept only
// when they come from the same spec and shard; refused with a message naming what changed.
//   auto done = previousRows(paths, spec, shard);   // run_id -> row; DataError on a changed spec
//   checkNoPreviousOutput(paths);                   // without --resume: UsageError if work exists
#pragma once

#include <cstddef>
#include <map>

#include "experiments/sweep/journal.hpp"
#include "experiments/sweep/shard.hpp"
#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

std::map<std::size_t, RunRecord> previousRows(const SweepPaths& paths, const SweepSpec& spec, const Shard& shard,
                                              std::size_t runsTotal);

// Throws UsageError when the CSV or CSV.partial exists (pass --resume or --overwrite).
void checkNoPreviousOutput(const SweepPaths& paths);

}  // namespace trussmorph::experiments
