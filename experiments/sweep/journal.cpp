#include "experiments/sweep/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"

namespace trussmorph::experiments {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw OutputError("cannot write '" + path + "': " + what + ": " + std::strerror(error));
}

}  // namespace

SweepPaths sweepPaths(const std::string& csvPath) {
  std::filesystem::path meta(csvPath);
  meta.replace_extension(".meta.json");
  return {csvPath, csvPath + ".partial", meta.string()};
}

std::string runsCsvText(const std::map<std::size_t, RunRecord>& rows) {
  std::string text = core::csvRecord(runHeader());
  for (const auto& [id, row] : rows) text += core::csvRecord(csvFields(row));
  return text;
}

RowJournal::RowJournal(SweepPaths paths, std::map<std::size_t, RunRecord> previous)
    : paths_(std::move(paths)), rows_(std::move(previous)) {
  core::writeFileAtomically(paths_.partial, runsCsvText(rows_));
  fd_ = ::open(paths_.partial.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) fail(paths_.partial, "cannot open for appending", errno);
}

RowJournal::~RowJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void RowJournal::append(RunRecord record) {
  const std::string line = core::csvRecord(csvFields(record));
  const std::lock_guard lock(mutex_);
  // One write per row: a kill leaves whole rows, or at worst a torn last line that resume drops.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(paths_.partial, "append failed", n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  const std::size_t id = record.runId;
  rows_[id] = std::move(record);
}

std::map<std::size_t, RunRecord> readRunRecords(const std::string& text, const std::string& origin, bool allowTornTail) {
  const core::CsvText csv = core::parseCsv(text, origin);
  if (csv.completeBytes != text.size() && !allowTornTail) {
    throw DataError(origin + ": the last line is incomplete (no line end): a part written by a killed sweep?");
  }
  const core::CsvRecord& header = runHeader();
  if (csv.records.empty() || csv.records.front() != header) {
    throw DataError(origin + ": line 1: the header is not the runs.csv header of this trussmorph (" +
                    std::to_string(header.size()) + " columns from " + header.front() + " to " + header.back() + ")");
  }
  std::map<std::size_t, RunRecord> rows;
  for (std::size_t i = 1; i < csv.records.size(); ++i) {
    const std::string where = origin + ": record " + std::to_string(i + 1);
    RunRecord record = readRunRecord(csv.records[i], where);
    const std::size_t id = record.runId;
    if (!rows.emplace(id, std::move(record)).second) throw DataError(where + ": run_id " + std::to_string(id) + " appears twice");
  }
  return rows;
}

void RowJournal::finish() {
  const std::lock_guard lock(mutex_);
  core::writeFileAtomically(paths_.csv, runsCsvText(rows_));
  ::close(fd_);
  fd_ = -1;
  ::unlink(paths_.partial.c_str());
}

}  // namespace trussmorph::experiments
