// Merging the part files of a sharded sweep into one runs CSV: all parts from the same spec, no run
// missing or duplicated; the merged CSV (sorted by run_id) and its meta written atomically.
//   MergeReport r = mergeParts({"out/runs.shard-0-of-2.csv", "out/runs.shard-1-of-2.csv"}, "out/runs.csv");
//   // DataError naming the files and runs when a run is missing or duplicated, or specs differ
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace trussmorph::experiments {

struct MergeReport {
  std::size_t runs = 0;
  std::size_t parts = 0;
};

// Each part needs its meta file beside it (sweepPaths(part).meta).
MergeReport mergeParts(const std::vector<std::string>& parts, const std::string& output);

}  // namespace trussmorph::experiments
