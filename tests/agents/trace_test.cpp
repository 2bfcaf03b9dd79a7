#include <catch2/catch.hpp>

#include "agents/trace.hpp"
#include "core/errors.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;

TEST_CASE("trace CSV round trips exactly, times included", "[trace]") {
  Trace t;
  t.push_back(TraceRow{0, Action::start, 0, 0, std::nullopt, planning::Node{0, 0, 0}, planning::Node{1, 0, 0}});
  t.push_back(TraceRow{1, Action::start, 0, 0, std::nullopt, std::nullopt, std::nullopt});
  t.push_back(TraceRow{0, Action::translate, 0.1, 0.1 + 1.0 / 3.0, 7, planning::Node{0, 0, 0}, planning::Node{1, 0, 0}});
  t.push_back(TraceRow{0, Action::store, 6.000000000000001, 10, 7, planning::Node{1, 0, 0}, std::nullopt});
  const std::string text = traceCsv(t);
  CHECK(text.rfind(std::string(kTraceHeader) + "\n", 0) == 0);
  CHECK(readTraceCsv(text, "t.csv") == t);
  CHECK(traceCsv(readTraceCsv(text, "t.csv")) == text);
}

TEST_CASE("malformed trace CSV is a data error naming the line", "[trace][errors]") {
  const std::string header = std::string(kTraceHeader) + "\n";
  CHECK_THROWS_WITH(readTraceCsv("", "t.csv"), Catch::Contains("t.csv: empty file"));
  CHECK_THROWS_WITH(readTraceCsv("robot,action\n", "t.csv"), Catch::Contains("t.csv:1: expected the header"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,start,0,0\n", "t.csv"), Catch::Contains("t.csv:2: expected 11"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,fly,0,0,,,,,,,\n", "t.csv"), Catch::Contains("unknown action 'fly'"));
  CHECK_THROWS_WITH(readTraceCsv(header + "x,start,0,0,,,,,,,\n", "t.csv"), Catch::Contains("robot: expected"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,wait,2,1,,,,,,,\n", "t.csv"), Catch::Contains("before t_start_s"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,wait,-1,1,,,,,,,\n", "t.csv"), Catch::Contains("t_start_s"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,step,0,1,,0,0,0,3,0,0\n", "t.csv"), Catch::Contains("not a lattice bar"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,step,0,1,,0,0,,1,0,0\n", "t.csv"), Catch::Contains("three integers"));
  CHECK_THROWS_WITH(readTraceCsv(header + "0,step,0,1,,,,,1,0,0\n", "t.csv"), Catch::Contains("b is given without a"));
  CHECK_THROWS_AS(readTraceFile("/nonexistent/trace.csv"), MissingInputError);
}

TEST_CASE("a trace is read with the CSV grammar of runs.csv: quoted fields, CRLF, a last line without LF", "[trace]") {
  const std::string header = std::string(kTraceHeader) + "\n";
  const Trace plain = readTraceCsv(header + "3,wait,1,2,,,,,,,\n", "t.csv");
  REQUIRE(plain.size() == 1);
  CHECK(readTraceCsv(header + "\"3\",\"wait\",1,2,,,,,,,\r\n", "t.csv") == plain);
  CHECK(readTraceCsv(header + "3,wait,1,2,,,,,,,", "t.csv") == plain);
  CHECK_THROWS_WITH(readTraceCsv(header + "\n\n3,wait,1,2,,,,,,", "t.csv"), Catch::Contains("t.csv:4: expected 11"));
  CHECK_THROWS_WITH(readTraceCsv(header + "3,\"wait,1,2,,,,,,,\n", "t.csv"), Catch::Contains("t.csv: line 2: a quoted field is not closed"));
  CHECK_THROWS_WITH(readTraceCsv(header + "3,wa\"it,1,2,,,,,,,\n", "t.csv"), Catch::Contains("t.csv: line 2: a quote inside an unquoted field"));
}
