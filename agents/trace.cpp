#include "agents/trace.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/number_format.hpp"
#include "core/text_io.hpp"

namespace trussmorph::agents {

namespace {

void writeNode(std::ostream& out, const std::optional<planning::Node>& n) {
  if (n) {
    out << ',' << n->x << ',' << n->y << ',' << n->z;
  } else {
    out << ",,,";
  }
}

template <typename T>
bool parseWhole(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end && !text.empty();
}

class LineParser {
 public:
  LineParser(std::string origin, std::size_t line) : where_(std::move(origin) + ":" + std::to_string(line) + ": ") {}

  [[noreturn]] void fail(const std::string& what) const { throw DataError(where_ + what); }

  std::size_t index(std::string_view field, const char* name) const {
    std::size_t value = 0;
    if (!parseWhole(field, value)) fail(std::string(name) + ": expected a non-negative integer, got '" + core::excerpt(field) + "'");
    return value;
  }

  double time(std::string_view field, const char* name) const {
    double value = 0;
    if (!parseWhole(field, value) || !std::isfinite(value) || value < 0) {
      fail(std::string(name) + ": expected a finite time >= 0 in seconds, got '" + core::excerpt(field) + "'");
    }
    return value;
  }

  std::optional<planning::Node> node(const core::CsvRecord& f, std::size_t first, const char* name) const {
    const bool none = f[first].empty() && f[first + 1].empty() && f[first + 2].empty();
    if (none) return std::nullopt;
    int xyz[3] = {0, 0, 0};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!parseWhole(f[first + k], xyz[k]) || std::abs(xyz[k]) > planning::kCoordinateLimit) {
        fail(std::string(name) + ": expected three integers within +-" + std::to_string(planning::kCoordinateLimit) +
             " or three empty fields, got '" +
             core::excerpt(f[first] + "," + f[first + 1] + "," + f[first + 2]) + "'");
      }
    }
    return planning::Node{xyz[0], xyz[1], xyz[2]};
  }

 private:
  std::string where_;
};

TraceRow parseRow(const core::CsvRecord& f, const LineParser& p) {
  if (f.size() != 11) p.fail("expected 11 comma-separated fields, got " + std::to_string(f.size()));
  TraceRow row;
  row.robot = p.index(f[0], "robot");
  const auto action = actionFromString(f[1]);
  if (!action) p.fail("unknown action '" + core::excerpt(f[1]) + "'");
  row.action = *action;
  row.start = p.time(f[2], "t_start_s");
  row.end = p.time(f[3], "t_end_s");
  if (row.end < row.start) p.fail("t_end_s is before t_start_s");
  if (!f[4].empty()) row.element = p.index(f[4], "element");
  row.a = p.node(f, 5, "a");
  row.b = p.node(f, 8, "b");
  if (row.b && !row.a) p.fail("b is given without a");
  if (row.a && row.b && !planning::makeBar(*row.a, *row.b)) {
    p.fail(planning::toString(*row.a) + "-" + planning::toString(*row.b) + " is not a lattice bar");
  }
  return row;
}

}  // namespace

void writeTraceCsv(const Trace& trace, std::ostream& out) {
  out << kTraceHeader << '\n';
  for (const TraceRow& r : trace) {
    out << r.robot << ',' << toString(r.action) << ',';
    out << core::shortestDouble(r.start);
    out << ',';
    out << core::shortestDouble(r.end);
    out << ',';
    if (r.element) out << *r.element;
    writeNode(out, r.a);
    writeNode(out, r.b);
    out << '\n';
  }
}

std::string traceCsv(const Trace& trace) {
  std::ostringstream out;
  writeTraceCsv(trace, out);
  return out.str();
}

Trace readTraceCsv(const std::string& text, const std::string& origin) {
  const std::string emptyMessage = origin + ": empty file, expected the header '" + std::string(kTraceHeader) + "'";
  if (text.empty()) throw DataError(emptyMessage);
  // A whole file: its last line need not end in LF.
  const std::string ended = text.back() == '\n' ? std::string() : text + '\n';
  const std::string_view csv = ended.empty() ? std::string_view(text) : std::string_view(ended);
  core::CsvReader reader(csv, origin);
  core::CsvRecord record;
  Trace trace;
  bool header = false;
  while (reader.next(record)) {
    if (!header) {
      std::string line;
      for (std::size_t k = 0; k < record.size(); ++k) line += (k == 0 ? "" : ",") + record[k];
      if (line != kTraceHeader) throw DataError(origin + ":1: expected the header '" + std::string(kTraceHeader) + "'");
      header = true;
      continue;
    }
    if (record.size() == 1 && record.front().empty()) continue;
    trace.push_back(parseRow(record, LineParser(origin, reader.line())));
  }
  if (reader.completeBytes() != csv.size()) {
    throw DataError(origin + ": line " + std::to_string(reader.line() + 1) + ": a quoted field is not closed");
  }
  if (!header) throw DataError(emptyMessage);
  return trace;
}

Trace readTraceFile(const std::string& path) { return readTraceCsv(core::readTextFile(path), path); }

std::optional<planning::Bar> rowBar(const TraceRow& row) {
  if (!row.a || !row.b) return std::nullopt;
  return planning::makeBar(*row.a, *row.b);
}

}  // namespace trussmorph::agents
