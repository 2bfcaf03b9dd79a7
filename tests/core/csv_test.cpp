#include <catch2/catch.hpp>

#include <limits>

#include "core/csv.hpp"
#include "core/errors.hpp"

using namespace trussmorph;
using namespace trussmorph::core;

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

TEST_CASE("a CSV number is the shortest round-trip text, and an empty field for NaN and infinities") {
  CHECK(csvDouble(12.5) == "12.5");
  CHECK(csvDouble(std::numeric_limits<double>::quiet_NaN()).empty());
  CHECK(csvDouble(-std::numeric_limits<double>::infinity()).empty());
}

TEST_CASE("CsvReader gives one record at a time with the line it starts on, reusing the caller's record") {
  const std::string text = "a,b,c\n\"x\ny\",z\nlast\n";
  CsvReader reader(text, "r.csv");
  CsvRecord record;
  REQUIRE(reader.next(record));
  CHECK(record == CsvRecord{"a", "b", "c"});
  CHECK(reader.line() == 1);
  REQUIRE(reader.next(record));
  CHECK(record == CsvRecord{"x\ny", "z"});
  CHECK(reader.line() == 2);
  REQUIRE(reader.next(record));
  CHECK(record == CsvRecord{"last"});
  CHECK(reader.line() == 4);
  CHECK_FALSE(reader.next(record));
  CHECK(reader.completeBytes() == text.size());
  CHECK(parseCsv(text, "r.csv").records.size() == 3);
}
