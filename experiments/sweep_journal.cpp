#include "experiments/sweep_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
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

std::string csvText(const core::CsvRecord& header, const std::map<std::size_t, core::CsvRecord>& rows) {
  std::string text = core::csvRecord(header);
  for (const auto& [id, row] : rows) text += core::csvRecord(row);
  return text;
}

RowJournal::RowJournal(SweepPaths paths, core::CsvRecord header, std::map<std::size_t, core::CsvRecord> previous)
    : paths_(std::move(paths)), header_(std::move(header)), rows_(std::move(previous)) {
  core::writeFileAtomically(paths_.partial, csvText(header_, rows_));
  fd_ = ::open(paths_.partial.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) fail(paths_.partial, "cannot open for appending", errno);
}

RowJournal::~RowJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void RowJournal::append(std::size_t runId, core::CsvRecord row) {
  const std::string line = core::csvRecord(row);
  const std::lock_guard lock(mutex_);
  // One write per row: a kill leaves whole rows, or at worst a torn last line that resume drops.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(paths_.partial, "append failed", n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  rows_[runId] = std::move(row);
}

std::map<std::size_t, core::CsvRecord> readRunRows(const std::string& text, const std::string& origin, const core::CsvRecord& header,
                                             bool allowTornTail) {
  const core::CsvText csv = core::parseCsv(text, origin);
  if (csv.completeBytes != text.size() && !allowTornTail) {
    throw DataError(origin + ": the last line is incomplete (no line end): a part written by a killed sweep?");
  }
  if (csv.records.empty() || csv.records.front() != header) {
    throw DataError(origin + ": line 1: the header is not the runs.csv header of this trussmorph (" +
                    std::to_string(header.size()) + " columns from run_id to trussmorph_version)");
  }
  std::map<std::size_t, core::CsvRecord> rows;
  for (std::size_t i = 1; i < csv.records.size(); ++i) {
    const core::CsvRecord& record = csv.records[i];
    const std::string where = origin + ": record " + std::to_string(i + 1);
    if (record.size() != header.size()) {
      throw DataError(where + ": " + std::to_string(record.size()) + " fields, expected " + std::to_string(header.size()));
    }
    std::size_t id = 0;
    const std::string& text = record.front();
    const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (text.empty() || error != std::errc() || stop != text.data() + text.size()) {
      throw DataError(where + ": run_id '" + text + "' is not a non-negative integer");
    }
    if (!rows.emplace(id, record).second) throw DataError(where + ": run_id " + text + " appears twice");
  }
  return rows;
}

void RowJournal::finish() {
  const std::lock_guard lock(mutex_);
  core::writeFileAtomically(paths_.csv, csvText(header_, rows_));
  ::close(fd_);
  fd_ = -1;
  ::unlink(paths_.partial.c_str());
}

}  // namespace trussmorph::experiments
