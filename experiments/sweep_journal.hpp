// The runs CSV on disk. Rows as runs finish: appended to CSV.partial, one write(2) per row, so a killed
// sweep keeps every finished row; at the end the final CSV is written sorted by run_id and renamed.
//   RowJournal journal(paths, header, previousRows);   journal.append(row);   // any thread
//   journal.finish();   // runs.csv sorted by run_id, runs.csv.partial removed
//   auto rows = readRunRows(text, "runs.csv", runColumns(), false);   // reading them back
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>

#include "core/csv.hpp"

namespace trussmorph::experiments {

// The files of one sweep (or one shard's part): CSV, CSV.partial and the meta file beside them.
struct SweepPaths {
  std::string csv;      // out/runs.csv
  std::string partial;  // out/runs.csv.partial
  std::string meta;     // out/runs.meta.json
};
SweepPaths sweepPaths(const std::string& csvPath);

class RowJournal {
 public:
  // Starts CSV.partial afresh (atomically) with the header and `previous` rows (resume), then
  // keeps it open for appending. Throws OutputError when it cannot.
  RowJournal(SweepPaths paths, core::CsvRecord header, std::map<std::size_t, core::CsvRecord> previous);
  RowJournal(const RowJournal&) = delete;
  RowJournal& operator=(const RowJournal&) = delete;
  ~RowJournal();

  // Thread-safe; the row's first field is its run_id.
  void append(std::size_t runId, core::CsvRecord row);
  // Writes the final CSV (header, rows by run_id) atomically and removes CSV.partial.
  void finish();
  const std::map<std::size_t, core::CsvRecord>& rows() const { return rows_; }

 private:
  SweepPaths paths_;
  core::CsvRecord header_;
  std::map<std::size_t, core::CsvRecord> rows_;
  std::mutex mutex_;
  int fd_ = -1;
};

// The whole text of a sweep CSV: the header, then the rows in order.
std::string csvText(const core::CsvRecord& header, const std::map<std::size_t, core::CsvRecord>& rows);

// The rows of a runs CSV (or its .partial) by run_id, in any order in the file. The header must
// equal `header`; with `allowTornTail` an unterminated last line is dropped (a write cut short by a
// kill), otherwise it is an error. Throws DataError naming `origin` and the line for a bad header,
// a wrong field count, a bad or duplicated run_id.
std::map<std::size_t, core::CsvRecord> readRunRows(const std::string& text, const std::string& origin, const core::CsvRecord& header,
                                             bool allowTornTail);

}  // namespace trussmorph::experiments
