// The runs CSV on disk. Rows as runs finish: appended to CSV.partial, one write(2) per row, so a killed
// sweep keeps every finished row; at the end the final CSV is written sorted by run_id and renamed.
//   RowJournal journal(paths, previousRows);   journal.append(record);   // any thread
//   journal.finish();   // runs.csv sorted by run_id, runs.csv.partial removed
//   auto rows = readRunRecords(text, "runs.csv", false);   // reading them back
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>

#include "experiments/sweep/run_record.hpp"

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
  RowJournal(SweepPaths paths, std::map<std::size_t, RunRecord> previous);
  RowJournal(const RowJournal&) = delete;
  RowJournal& operator=(const RowJournal&) = delete;
  ~RowJournal();

  // Thread-safe.
  void append(RunRecord record);
  // Writes the final CSV (header, rows by run_id) atomically and removes CSV.partial.
  void finish();
  const std::map<std::size_t, RunRecord>& rows() const { return rows_; }

 private:
  SweepPaths paths_;
  std::map<std::size_t, RunRecord> rows_;
  std::mutex mutex_;
  int fd_ = -1;
};

// The whole text of a runs CSV: the header, then the rows in run_id order.
std::string runsCsvText(const std::map<std::size_t, RunRecord>& rows);

// The rows of a runs CSV (or its .partial) by run_id, in any order in the file. The header must be
// runHeader(); with `allowTornTail` an unterminated last line is dropped (a write cut short by a
// kill), otherwise it is an error. Throws DataError naming `origin` and the record for a bad header,
// a wrong field count, a field that does not read as its column's type, a duplicated run_id.
std::map<std::size_t, RunRecord> readRunRecords(const std::string& text, const std::string& origin, bool allowTornTail);

}  // namespace trussmorph::experiments
