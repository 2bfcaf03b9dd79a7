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

bool CsvReader::next(CsvRecord& record) {
  std::size_t fields = 0;
  std::size_t i = i_;
  std::size_t line = line_;
  const auto fail = [&](const std::string& why) {
    throw DataError(origin_ + ": line " + std::to_string(line) + ": " + why);
  };
  const auto field = [&]() -> std::string& {
    if (fields == record.size()) record.emplace_back();
    std::string& f = record[fields];
    f.clear();
    return f;
  };
  std::string* current = &field();
  bool started = false;  // the current field has content (for the quote rule)
  while (i < text_.size()) {
    const char c = text_[i];
    if (c == '"') {
      if (started) fail("a quote inside an unquoted field");
      std::size_t j = i + 1;
      bool closed = false;
      while (j < text_.size()) {
        if (text_[j] == '"') {
          if (j + 1 < text_.size() && text_[j + 1] == '"') {
            *current += '"';
            j += 2;
            continue;
          }
          closed = true;
          ++j;
          break;
        }
        if (text_[j] == '\n') ++line;
        *current += text_[j++];
      }
      if (!closed) return false;
      i = j;
      started = true;
      if (i < text_.size() && text_[i] != ',' && text_[i] != '\n' && text_[i] != '\r') fail("text after a closing quote");
    } else if (c == ',') {
      ++fields;
      current = &field();
      started = false;
      ++i;
    } else if (c == '\n' || (c == '\r' && i + 1 < text_.size() && text_[i + 1] == '\n')) {
      i += c == '\r' ? 2 : 1;
      record.resize(fields + 1);
      recordLine_ = line_;
      i_ = completeBytes_ = i;
      line_ = line + 1;
      return true;
    } else if (c == '\r' && i + 1 == text_.size()) {
      return false;
    } else {
      *current += c;
      started = true;
      ++i;
    }
  }
  return false;
}

CsvText parseCsv(std::string_view text, const std::string& origin) {
  CsvText out;
  CsvReader reader(text, origin);
  CsvRecord record;
  while (reader.next(record)) out.records.push_back(record);
  out.completeBytes = reader.completeBytes();
  return out;
}

}  // namespace trussmorph::core
