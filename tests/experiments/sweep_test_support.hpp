// Helpers for the sweep tests: write a sweep file, read a runs CSV back with the wall-time columns
// blanked, and spawn the CLI in the background (fork/exec) to kill it midway.
//   auto rows = comparableRows(dir.file("runs.csv"));
//   pid_t pid = spawnTrussmorph({"sweep", spec, "-o", out}, {{"SLURM_ARRAY_TASK_ID", "1"}});
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "experiments/sweep/run_record.hpp"
#include "run_cli.hpp"

namespace trussmorph::testing {

using core::CsvRecord;

inline const std::string kSweepData = std::string(TRUSSMORPH_TEST_DATA) + "/sweeps";
inline const std::string kSmall = kSweepData + "/small.json";  // a small sweep file

inline std::string writeSpec(const ScratchDir& dir, const std::string& name, const nlohmann::json& spec) {
  const std::string path = dir.file(name);
  std::ofstream(path) << spec.dump(1) << "\n";
  return path;
}

inline std::vector<CsvRecord> csvRows(const std::string& path) {
  return core::parseCsv(readWholeFile(path), path).records;
}

// The records (header first) with every wall-time field emptied.
inline std::vector<CsvRecord> comparableRows(const std::string& path) {
  std::vector<CsvRecord> rows = csvRows(path);
  if (rows.empty()) return rows;
  const CsvRecord header = rows.front();
  for (CsvRecord& row : rows) {
    for (std::size_t i = 0; i < row.size() && i < header.size(); ++i) {
      if (experiments::isWallTimeColumn(header[i]) && &row != &rows.front()) row[i].clear();
    }
  }
  return rows;
}

// The value of `column` in every data row.
inline std::vector<std::string> columnValues(const std::vector<CsvRecord>& rows, const std::string& column) {
  std::vector<std::string> values;
  std::size_t index = 0;
  while (index < rows.front().size() && rows.front()[index] != column) ++index;
  for (std::size_t r = 1; r < rows.size(); ++r) values.push_back(rows[r].at(index));
  return values;
}

// Starts `trussmorph args...` with extra environment variables, stdout/stderr to /dev/null.
inline pid_t spawnTrussmorph(const std::vector<std::string>& args,
                             const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  for (const auto& [name, value] : env) ::setenv(name.c_str(), value.c_str(), 1);
  ::signal(SIGINT, SIG_DFL);  // a background shell may have set it to ignored, which exec keeps
  const int null = ::open("/dev/null", O_WRONLY);  // dup2, not freopen: the parent's buffers stay unflushed here
  ::dup2(null, STDOUT_FILENO);
  ::dup2(null, STDERR_FILENO);
  std::vector<char*> argv{const_cast<char*>(TRUSSMORPH_CLI)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(TRUSSMORPH_CLI, argv.data());
  ::_exit(127);
}

// Waits until `path` holds at least `rows` complete data rows; false after `timeout`.
inline bool waitForRows(const std::string& path, std::size_t rows, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = readWholeFile(path);
    if (!text.empty() && core::parseCsv(text, path).records.size() >= rows + 1) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// The exit status, or 128 + signal.
inline int waitFor(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

}  // namespace trussmorph::testing
