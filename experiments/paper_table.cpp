#include "experiments/paper_table.hpp"

#include <filesystem>
#include <system_error>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/parse_integer.hpp"
#include "core/text_io.hpp"

namespace trussmorph::experiments {

namespace fs = std::filesystem;

namespace {

const core::CsvRecord kHeader = {"source", "target", "moving_trusses", "cost_steps", "total_queue"};
const fs::path kRelative = fs::path("shared") / "reference" / "table1.csv";

bool exists(const fs::path& path, std::vector<std::string>& tried) {
  tried.push_back(path.string());
  std::error_code ignored;
  return fs::is_regular_file(path, ignored);
}

}  // namespace

std::optional<std::string> findPaperTable(std::vector<std::string>& tried) {
  const fs::path fromWorkingDir = fs::path("..") / kRelative;
  if (exists(fromWorkingDir, tried)) return fromWorkingDir.string();
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  for (fs::path dir = executable.parent_path(); dir.has_relative_path(); dir = dir.parent_path()) {
    if (exists(dir / kRelative, tried)) return (dir / kRelative).string();
  }
  return std::nullopt;
}

std::vector<PaperRow> readPaperTable(const std::string& path) {
  std::string text = core::readTextFile(path);
  if (!text.empty() && text.back() != '\n') text += '\n';  // a whole file: its last line need not end in LF
  const core::CsvText csv = core::parseCsv(text, path);
  if (csv.records.empty() || csv.records.front() != kHeader) {
    std::string header = core::csvRecord(kHeader);
    header.pop_back();
    throw DataError(path + ": line 1: expected the header '" + header + "'");
  }
  std::vector<PaperRow> rows;
  for (std::size_t i = 1; i < csv.records.size(); ++i) {
    const core::CsvRecord& record = csv.records[i];
    if (record.size() == 1 && record.front().empty()) continue;
    const std::string where = path + ": row " + std::to_string(i + 1);
    if (record.size() != kHeader.size()) {
      throw DataError(where + ": expected " + std::to_string(kHeader.size()) + " fields, got " + std::to_string(record.size()));
    }
    rows.push_back({record[0], record[1], core::parseInteger<long, DataError>(record[2], where + ": moving_trusses"),
                    core::parseInteger<long, DataError>(record[3], where + ": cost_steps"),
                    core::parseInteger<long, DataError>(record[4], where + ": total_queue")});
  }
  return rows;
}

const PaperRow* findPaperRow(const std::vector<PaperRow>& rows, const std::string& source, const std::string& target) {
  for (const PaperRow& r : rows) {
    if (r.source == source && r.target == target) return &r;
  }
  return nullptr;
}

}  // namespace trussmorph::experiments
