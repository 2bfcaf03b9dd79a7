// Sharding a sweep over machines: shard I of N runs the run ids with id % N == I and writes its
// own part file; from --shard I/N, else from Slurm's job-array variables.
//   Shard s = parseShard("1/3");   if (s.contains(run.id)) ...
//   std::string part = partPath("out/runs.csv", s);   // "out/runs.shard-1-of-3.csv"
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace trussmorph::experiments {

struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool contains(std::size_t runId) const { return runId % count == index; }
  bool whole() const { return count == 1; }
  bool operator==(const Shard&) const = default;
};

// "I/N" with 0 <= I < N; UsageError otherwise.
Shard parseShard(const std::string& text);

// From SLURM_ARRAY_TASK_ID minus SLURM_ARRAY_TASK_MIN (0 when unset) and SLURM_ARRAY_TASK_COUNT,
// each as read by `getenv`; nullopt when ID or COUNT is unset; UsageError when they are malformed.
std::optional<Shard> shardFromSlurm(const std::function<const char*(const char*)>& getenv);

// The CSV path a shard writes: `csvPath` itself for the whole sweep, else with ".shard-I-of-N"
// inserted before the extension.
std::string partPath(const std::string& csvPath, const Shard& shard);

}  // namespace trussmorph::experiments
