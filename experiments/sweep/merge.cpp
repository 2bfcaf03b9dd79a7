#include "experiments/sweep/merge.hpp"

#include <algorithm>
#include <map>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "experiments/sweep/journal.hpp"
#include "experiments/sweep/meta.hpp"

namespace trussmorph::experiments {

namespace {

std::string missingList(const std::map<std::size_t, RunRecord>& rows, std::size_t total) {
  std::string list;
  std::size_t missing = 0;
  for (std::size_t id = 0; id < total; ++id) {
    if (rows.count(id)) continue;
    if (++missing <= 10) list += (list.empty() ? "" : ", ") + std::to_string(id);
  }
  if (missing == 0) return "";
  return std::to_string(missing) + " of " + std::to_string(total) + " runs missing (run_id " + list +
         (missing > 10 ? ", ..." : "") + "): is a part missing or unfinished?";
}

}  // namespace

MergeReport mergeParts(const std::vector<std::string>& parts, const std::string& output) {
  if (parts.empty()) throw UsageError("merge: no part files given");
  std::map<std::size_t, RunRecord> rows;
  std::map<std::size_t, std::string> origin;
  SweepMeta merged;
  std::string firstPart;
  for (const std::string& part : parts) {
    const SweepMeta meta = readMeta(sweepPaths(part).meta);
    if (firstPart.empty()) {
      merged = meta;
      merged.hosts.clear();
      merged.resumed.clear();
      firstPart = part;
    } else if (meta.specId != merged.specId || meta.runsTotal != merged.runsTotal) {
      throw DataError("mixed specs: " + firstPart + " is from sweep spec " + merged.specId + ", " + part +
                      " from " + meta.specId + " (changed: " + changedSpecKeys(merged.spec, meta.spec) + ")");
    }
    for (const std::string& host : meta.hosts) {
      if (std::find(merged.hosts.begin(), merged.hosts.end(), host) == merged.hosts.end()) merged.hosts.push_back(host);
    }
    merged.resumed.insert(merged.resumed.end(), meta.resumed.begin(), meta.resumed.end());
    merged.started = std::min(merged.started, meta.started);
    merged.finished = meta.finished.empty() || merged.finished.empty() ? "" : std::max(merged.finished, meta.finished);
    for (auto& [id, row] : readRunRecords(core::readTextFile(part), part, false)) {
      const std::string run = "run " + std::to_string(id);
      if (row.specId != meta.specId) {
        throw DataError(part + ": " + run + " has spec_id " + row.specId + ", its meta says " + meta.specId);
      }
      if (id >= meta.runsTotal) throw DataError(part + ": " + run + " is not a run of this sweep");
      if (const auto seen = origin.find(id); seen != origin.end()) {
        throw DataError(run + " is in both " + seen->second + " and " + part);
      }
      origin.emplace(id, part);
      rows.emplace(id, std::move(row));
    }
  }
  if (const std::string missing = missingList(rows, merged.runsTotal); !missing.empty()) {
    throw DataError("" + missing);
  }
  merged.shard = Shard{};
  merged.runsInShard = rows.size();
  merged.statusCounts.clear();
  for (const auto& [id, row] : rows) ++merged.statusCounts[std::string(toString(row.status))];
  core::writeFileAtomically(output, runsCsvText(rows));
  writeMeta(merged, sweepPaths(output).meta);
  return {rows.size(), parts.size()};
}

}  // namespace trussmorph::experiments
