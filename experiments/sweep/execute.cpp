#include "experiments/sweep/execute.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include <spdlog/logger.h>

#include "core/errors.hpp"
#include "core/log.hpp"
#include "experiments/sweep/grid.hpp"
#include "experiments/sweep/journal.hpp"
#include "experiments/sweep/meta.hpp"
#include "experiments/sweep/resume.hpp"
#include "experiments/sweep/run_record.hpp"
#include "experiments/sweep/run.hpp"

namespace trussmorph::experiments {

namespace {

void createDirectories(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw OutputError("cannot create directory '" + dir.string() + "': " + error.message());
}

SweepMeta startMeta(const SweepSpec& spec, const SweepSettings& settings, const SweepPaths& paths, std::size_t total,
                    std::size_t inShard) {
  if (settings.resume && std::filesystem::exists(paths.meta)) {
    SweepMeta meta = readMeta(paths.meta);
    meta.resumed.push_back(utcNow());
    const std::string host = hostName();
    if (std::find(meta.hosts.begin(), meta.hosts.end(), host) == meta.hosts.end()) meta.hosts.push_back(host);
    meta.version = newMeta(spec, settings.shard, total, inShard).version;
    meta.finished.clear();
    meta.statusCounts.clear();
    return meta;
  }
  return newMeta(spec, settings.shard, total, inShard);
}

// Runs `todo` on `jobs` threads; the first exception (an output failure) stops the others and
// is rethrown after they join.
void runPool(const std::vector<SweepRun>& todo, unsigned jobs, auto&& runOne) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto worker = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      try {
        runOne(todo[i]);
      } catch (...) {
        const std::lock_guard lock(failureMutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> threads;
  const std::size_t count = std::min<std::size_t>(std::max(1u, jobs), todo.size());
  for (std::size_t t = 0; t < count; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

unsigned defaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

SweepReport runSweep(const SweepSpec& spec, const SweepSettings& settings) {
  const std::vector<SweepRun> all = expandRuns(spec);
  std::vector<SweepRun> mine;
  for (const SweepRun& run : all) {
    if (settings.shard.contains(run.id)) mine.push_back(run);
  }
  const SweepPaths paths = sweepPaths(partPath(settings.csvPath, settings.shard));
  std::map<std::size_t, RunRecord> previous;
  if (settings.resume) {
    previous = previousRows(paths, spec, settings.shard, all.size());
  } else if (!settings.overwrite) {
    checkNoPreviousOutput(paths);
  }
  createDirectories(std::filesystem::path(paths.csv).parent_path());
  if (!settings.tracesDir.empty()) createDirectories(settings.tracesDir);

  SweepMeta meta = startMeta(spec, settings, paths, all.size(), mine.size());
  writeMeta(meta, paths.meta);
  std::vector<SweepRun> todo;
  for (const SweepRun& run : mine) {
    if (!previous.count(run.id)) todo.push_back(run);
  }
  SweepReport report{paths.csv, mine.size(), mine.size() - todo.size(), {}};
  RowJournal journal(paths, std::move(previous));
  SweepProgress progress(mine.size(), report.resumed, settings.progress, settings.progressInterval);
  SweepInputs inputs(spec);
  const std::string id = specId(spec);
  spdlog::logger& log = *core::moduleLogger("sweep");
  runPool(todo, settings.jobs, [&](const SweepRun& run) {
    const RunOutcome outcome = executeRun(spec, run, inputs, settings.tracesDir);
    if (outcome.status != RunStatus::ok) {
      log.info("run {} ({}, {} robots, {}): {}: {}", run.id, spec.pairs[run.pair].name(), run.robots,
                   run.policy->name, toString(outcome.status), outcome.reason);
    }
    journal.append(runRecord(spec, id, run, outcome));
    progress.runFinished(outcome.status != RunStatus::ok);
  });
  journal.finish();
  progress.finish();
  for (const auto& [run, row] : journal.rows()) ++report.statusCounts[std::string(toString(row.status))];
  meta.finished = utcNow();
  meta.statusCounts = report.statusCounts;
  writeMeta(meta, paths.meta);
  return report;
}

}  // namespace trussmorph::experiments
