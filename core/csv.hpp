// RFC 4180 CSV as trussmorph writes and reads it: LF line ends, a field is quoted only when it holds
// a comma, a quote, CR or LF; numbers in the C locale, doubles in the shortest round-trip form.
//   std::string line = csvRecord({"7", "G1->G2", csvDouble(12.5)});   // "7,G1->G2,12.5\n"
//   CsvText t = parseCsv(text, "runs.csv");   // t.records; a torn last record is left out
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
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

// Every record must end with LF (CRLF is accepted); a last record without its line end (a write
// cut short) is not returned and completeBytes stops before it. Throws DataError naming `origin`
// and the line for a quote inside an unquoted field or text after a closing quote.
CsvText parseCsv(std::string_view text, const std::string& origin);

}  // namespace trussmorph::core
