// runs.meta.json, beside each runs CSV: the expanded spec and its id, the shard, run counts,
// version, host, and start/finish times (UTC). Written atomically, read back by resume and merge.
//   SweepMeta m = newMeta(spec, shard, runsTotal, runsInShard);  writeMeta(m, paths.meta);
//   SweepMeta old = readMeta("out/runs.meta.json");   // MissingInputError / DataError
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/sweep/shard.hpp"
#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

struct SweepMeta {
  nlohmann::json spec;         // toJson(SweepSpec)
  std::string specId;
  Shard shard;
  std::size_t runsTotal = 0;   // runs in the whole sweep
  std::size_t runsInShard = 0;
  std::string version;
  std::vector<std::string> hosts;
  std::string started;         // "2024-05-01T12:00:00Z"
  std::vector<std::string> resumed;
  std::string finished;        // empty while running
  std::map<std::string, std::size_t> statusCounts;  // at finish
  bool operator==(const SweepMeta&) const = default;
};

SweepMeta newMeta(const SweepSpec& spec, const Shard& shard, std::size_t runsTotal, std::size_t runsInShard);
nlohmann::json toJson(const SweepMeta& meta);
// Throws DataError naming `origin` when a key is missing or has a wrong type or value (runs_total
// at most kMaxSweepRuns, runs_in_shard at most runs_total, shard index below count).
SweepMeta metaFromJson(const nlohmann::json& doc, const std::string& origin);
void writeMeta(const SweepMeta& meta, const std::string& path);
SweepMeta readMeta(const std::string& path);

// Now, as "YYYY-MM-DDTHH:MM:SSZ"; and this machine's host name.
std::string utcNow();
std::string hostName();

// The top-level keys whose values differ between two expanded specs, comma-separated.
std::string changedSpecKeys(const nlohmann::json& before, const nlohmann::json& after);

}  // namespace trussmorph::experiments
