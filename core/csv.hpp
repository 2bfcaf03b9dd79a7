// RFC 4180 CSV as trussmorph writes and reads it: LF line ends, a field is quoted only when it holds
// a comma, a quote, CR or LF; numbers in the C locale, doubles in the shortest round-trip form.
//   std::string line = csvRecord({"7", "G1->G2", csvDouble(12.5)});   // "7,G1->G2,12.5\n"
//   CsvText t = parseCsv(text, "runs.csv");   // t.records; a torn last record is left out
//   CsvReader r(text, "trace.csv"); CsvRecord rec; while (r.next(rec)) use(rec, r.line());
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace trussmorph::core {

using CsvRecord = std::vector<std::string>;

std::string csvField(std::string_view value);
// The fields joined by commas, each quoted when needed, ending in "\n".
std::string csvRecord(const CsvRecord& fields);

// shortestDouble(value), or "" (an empty field) for NaN and infinities.
std::string csvDouble(double value);

struct CsvText {
  std::vector<CsvRecord> records;
  std::size_t completeBytes = 0;  // bytes up to the end of the last complete record
};

// Reads records one at a time, reusing the caller's record: the one CSV grammar of trussmorph.
// Every record must end with LF (CRLF is accepted); next() returns false at the end of the text and
// at a last record without its line end (a write cut short), which completeBytes() then stops
// before. Throws DataError naming `origin` and the line for a quote inside an unquoted field or
// text after a closing quote.
class CsvReader {
 public:
  CsvReader(std::string_view text, std::string origin) : text_(text), origin_(std::move(origin)) {}
  bool next(CsvRecord& record);
  std::size_t line() const { return recordLine_; }  // the line the last record read starts on
  std::size_t completeBytes() const { return completeBytes_; }

 private:
  std::string_view text_;
  std::string origin_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t recordLine_ = 0;
  std::size_t completeBytes_ = 0;
};

// All complete records of `text` read by CsvReader. Every record must end with LF (CRLF is accepted); a last record without its line end (a write
// cut short) is not returned and completeBytes stops before it. Throws DataError naming `origin`
// and the line for a quote inside an unquoted field or text after a closing quote.
CsvText parseCsv(std::string_view text, const std::string& origin);

}  // namespace trussmorph::core
