#include "core/csv.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/number_format.hpp"

namespace trussmorph::core {

std::string csvField(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(value);
  std::string quoted = "\"";
  for (char c : value) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string csvRecord(const CsvRecord& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csvField(fields[i]);
  }
  return line + '\n';
}

std::string csvDouble(double value) { return std::isfinite(value) ? shortestDouble(value) : std::string(); }

CsvText parseCsv(std::string_view text, const std::string& origin) {
  CsvText out;
  CsvRecord record;
  std::string field;
  std::size_t line = 1;
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) {
    throw DataError(origin + ": line " + std::to_string(line) + ": " + why);
  };
  while (i < text.size()) {
    if (text[i] == '"') {
      if (!field.empty()) fail("a quote inside an unquoted field");
      std::size_t j = i + 1;
      bool closed = false;
      while (j < text.size()) {
        if (text[j] == '"') {
          if (j + 1 < text.size() && text[j + 1] == '"') {
            field += '"';
            j += 2;
            continue;
          }
          closed = true;
          ++j;
          break;
        }
        if (text[j] == '\n') ++line;
        field += text[j++];
      }
      if (!closed) return out;
      i = j;
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') fail("text after a closing quote");
      continue;
    }
    const char c = text[i];
    if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      ++i;
    } else if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      i += c == '\r' ? 2 : 1;
      record.push_back(std::move(field));
      field.clear();
      out.records.push_back(std::move(record));
      record.clear();
      out.completeBytes = i;
      ++line;
    } else if (c == '\r' && i + 1 == text.size()) {
      return out;
    } else {
      field += c;
      ++i;
    }
  }
  return out;
}

}  // namespace trussmorph::core
