#include "agents/trace.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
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

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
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
    if (!parseWhole(field, value)) fail(std::string(name) + ": expected a non-negative integer, got '" + std::string(field) + "'");
    return value;
  }

  double time(std::string_view field, const char* name) const {
    double value = 0;
    if (!parseWhole(field, value) || !std::isfinite(value) || value < 0) {
      fail(std::string(name) + ": expected a finite time >= 0 in seconds, got '" + std::string(field) + "'");
    }
    return value;
  }

  std::optional<planning::Node> node(const std::vector<std::string_view>& f, std::size_t first, const char* name) const {
    const bool none = f[first].empty() && f[first + 1].empty() && f[first + 2].empty();
    if (none) return std::nullopt;
    int xyz[3] = {0, 0, 0};
    for (std::size_t k = 0; k < 3; ++k) {
      if (!parseWhole(f[first + k], xyz[k])) {
        fail(std::string(name) + ": expected three integers or three empty fields, got '" + std::string(f[first]) +
             "," + std::string(f[first + 1]) + "," + std::string(f[first + 2]) + "'");
      }
    }
    return planning::Node{xyz[0], xyz[1], xyz[2]};
  }

 private:
  std::string where_;
};

TraceRow parseRow(std::string_view line, const LineParser& p) {
  const std::vector<std::string_view> f = splitFields(line);
  if (f.size() != 11) p.fail("expected 11 comma-separated fields, got " + std::to_string(f.size()));
  TraceRow row;
  row.robot = p.index(f[0], "robot");
  const auto action = actionFromString(f[1]);
  if (!action) p.fail("unknown action '" + std::string(f[1]) + "'");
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
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  Trace trace;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!header) {
      if (line != kTraceHeader) {
        throw DataError(origin + ":1: expected the header '" + std::string(kTraceHeader) + "'");
      }
      header = true;
      continue;
    }
    if (line.empty()) continue;
    trace.push_back(parseRow(line, LineParser(origin, number)));
  }
  if (!header) throw DataError(origin + ": empty file, expected the header '" + std::string(kTraceHeader) + "'");
  return trace;
}

Trace readTraceFile(const std::string& path) { return readTraceCsv(core::readTextFile(path), path); }

std::optional<planning::Bar> rowBar(const TraceRow& row) {
  if (!row.a || !row.b) return std::nullopt;
  return planning::makeBar(*row.a, *row.b);
}

}  // namespace trussmorph::agents
