#include "experiments/sweep/resume.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "experiments/sweep/meta.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

bool exists(const std::string& path) { return std::filesystem::exists(path); }

[[noreturn]] void refuse(const SweepPaths& paths, const std::string& why) {
  throw DataError("cannot resume " + paths.csv + ": " + why +
                  "; restore the original spec, or pass --overwrite to start afresh");
}

}  // namespace

void checkNoPreviousOutput(const SweepPaths& paths) {
  for (const std::string& path : {paths.partial, paths.csv}) {
    if (exists(path)) {
      throw UsageError(path + " exists" + (path == paths.partial ? " (an interrupted sweep)" : "") +
                       ": pass --resume to continue it or --overwrite to start afresh");
    }
  }
}

std::map<std::size_t, RunRecord> previousRows(const SweepPaths& paths, const SweepSpec& spec, const Shard& shard,
                                              std::size_t runsTotal) {
  const std::string id = specId(spec);
  if (exists(paths.meta)) {
    const SweepMeta meta = readMeta(paths.meta);
    if (meta.specId != id) {
      refuse(paths, "it was written by sweep spec " + meta.specId + ", this spec is " + id + " (changed: " +
                        changedSpecKeys(meta.spec, toJson(spec)) + ")");
    }
    if (meta.shard.index != shard.index || meta.shard.count != shard.count) {
      refuse(paths, "it holds shard " + std::to_string(meta.shard.index) + "/" + std::to_string(meta.shard.count) +
                        ", this is shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
    }
  }
  std::map<std::size_t, RunRecord> rows;
  for (const std::string& path : {paths.csv, paths.partial}) {
    if (!exists(path)) continue;
    for (auto& [run, row] : readRunRecords(core::readTextFile(path), path, path == paths.partial)) {
      const std::string runName = path + ": run " + std::to_string(run);
      if (row.specId != id) refuse(paths, runName + " has spec_id " + row.specId + ", this spec is " + id);
      if (run >= runsTotal || !shard.contains(run)) {
        refuse(paths, runName + " is not a run of this sweep" + (shard.whole() ? "" : " shard"));
      }
      rows.emplace(run, std::move(row));
    }
  }
  return rows;
}

}  // namespace trussmorph::experiments
