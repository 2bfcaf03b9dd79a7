// Running a sweep, or one shard of it, on a pool of local threads: skips runs already done
// (--resume), journals each row as it finishes, writes runs.meta.json and the final sorted CSV.
//   SweepSettings s;  s.csvPath = "out/runs.csv";  s.jobs = 4;
//   SweepReport r = runSweep(spec, s);   // r.csvPath written; r.statusCounts["ok"] ...
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "experiments/sweep/progress.hpp"
#include "experiments/sweep/shard.hpp"
#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

struct SweepSettings {
  std::string csvPath;              // the whole sweep's CSV; a shard writes partPath(csvPath, shard)
  unsigned jobs = 1;                // threads
  Shard shard;
  bool resume = false;              // keep rows already written by the same spec
  bool overwrite = false;           // discard earlier output instead of refusing
  std::string tracesDir;            // per-run trace CSVs when not empty
  ProgressMode progress = ProgressMode::quiet;
  double progressInterval = 10;     // seconds between log lines when stderr is not a terminal
};

struct SweepReport {
  std::string csvPath;      // the file written (a part path when sharded)
  std::size_t runs = 0;     // runs in this shard
  std::size_t resumed = 0;  // of them, found done already
  std::map<std::string, std::size_t> statusCounts;
};

// std::thread::hardware_concurrency(), at least 1.
unsigned defaultJobs();

// Throws UsageError / DataError before anything is written when the output or a resume does
// not fit; OutputError when writing fails (rows written so far stay in CSV.partial).
SweepReport runSweep(const SweepSpec& spec, const SweepSettings& settings);

}  // namespace trussmorph::experiments
