// The simulation trace: one row per primitive robot action, written and read as CSV.
//   writeTraceCsv(result.trace, out);                  // header robot,action,t_start_s,...
//   Trace t = readTraceCsv(text, "trace.csv");         // throws DataError naming the line
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "agents/robot.hpp"
#include "planning/lattice.hpp"

namespace trussmorph::agents {

// For bar actions a and b are the bar's ends with `a` the end at the robot's hinge (translate:
// from a to b); store/retrieve name the node in `a`; a depot start or wait names nothing.
struct TraceRow {
  std::size_t robot = 0;
  Action action = Action::wait;
  double start = 0;
  double end = 0;
  std::optional<std::size_t> element;
  std::optional<planning::Node> a;
  std::optional<planning::Node> b;
  bool operator==(const TraceRow&) const = default;
};

using Trace = std::vector<TraceRow>;

inline constexpr std::string_view kTraceHeader = "robot,action,t_start_s,t_end_s,element,ax,ay,az,bx,by,bz";

// Times are written in the shortest form that reads back to the same double.
void writeTraceCsv(const Trace& trace, std::ostream& out);
std::string traceCsv(const Trace& trace);
Trace readTraceCsv(const std::string& text, const std::string& origin);
// Throws MissingInputError when the file cannot be opened.
// The largest trace file readTraceFile accepts (K = 64 on the 10k box pair writes 12 MB).
inline constexpr std::uint64_t kMaxTraceFileBytes = std::uint64_t{4} << 30;  // 4 GiB
Trace readTraceFile(const std::string& path);

// The row's bar, when it names one.
std::optional<planning::Bar> rowBar(const TraceRow& row);

}  // namespace trussmorph::agents
