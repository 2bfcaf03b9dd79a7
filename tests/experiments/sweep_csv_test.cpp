#include <catch2/catch.hpp>

#include <cstdlib>

#include "experiments/sweep_csv.hpp"
#include "planning/errors.hpp"

using namespace trussmorph::experiments;

TEST_CASE("CSV fields are quoted only when needed and read back unchanged (RFC 4180)") {
  const CsvRecord fields = {"plain", "", "a,b", "say \"hi\"", "two\nlines", "cr\rhere"};
  const std::string line = csvRecord(fields);
  CHECK(line == "plain,,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\",\"cr\rhere\"\n");
  const CsvText back = parseCsv(line + line, "t.csv");
  REQUIRE(back.records.size() == 2);
  CHECK(back.records[0] == fields);
  CHECK(back.completeBytes == 2 * line.size());
  CHECK(parseCsv("a,b\r\nc,d\r\n", "t.csv").records.size() == 2);
}

TEST_CASE("a torn last record is left out and completeBytes stops before it") {
  const std::string whole = "h1,h2\n1,x\n";
  for (const std::string torn : {"2,y", "2,\"y", "2,\"y\"", "2,"}) {
    INFO(torn);
    const CsvText t = parseCsv(whole + torn, "p.csv");
    CHECK(t.records.size() == 2);
    CHECK(t.completeBytes == whole.size());
  }
}

TEST_CASE("malformed CSV is a DataError naming the line") {
  CHECK_THROWS_WITH(parseCsv("a,b\nx\"y,z\n", "m.csv"), Catch::Contains("m.csv: line 2"));
  CHECK_THROWS_WITH(parseCsv("a,\"b\"c\n", "m.csv"), Catch::Contains("after a closing quote"));
}

TEST_CASE("doubles are written in the shortest C-locale form that reads back exactly") {
  for (double v : {0.1, 1.0 / 3.0, 6553.269233854056, 1e-300, 12345678901234567.0, -2.5}) {
    const std::string text = formatDouble(v);
    CHECK(text.find(',') == std::string::npos);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
  }
  CHECK(formatDouble(12.5) == "12.5");
  CHECK(formatDouble(3.0) == "3");
  CHECK(formatDouble(std::numeric_limits<double>::quiet_NaN()).empty());
}
