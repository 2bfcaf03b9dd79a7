#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "tests/experiments/run_cli.hpp"

using namespace trussmorph;
using trussmorph::testing::ScratchDir;

TEST_CASE("Malformed JSON is reported at the line and column nlohmann reports, counted from the text") {
  const std::vector<std::string> texts{
      "", "{", "{\n  \"cubes\": [[0,0,0]]\n  \"bars\": []\n}", "{\"cubes\": [[0,0,0]],}", "\n\n   tru",
      "[1, 2, 3]\n]", "{\"cubes\": [[0,0,0]]\r\n,\r\n}"};
  for (const std::string& text : texts) {
    INFO(text);
    std::string theirs;
    try {
      [[maybe_unused]] const nlohmann::json parsed = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      const std::string what = e.what();
      theirs = what.substr(what.find(" at line ") + 1, what.find(": ") - what.find(" at line ") - 1);
    }
    REQUIRE_FALSE(theirs.empty());
    try {
      (void)core::parseJsonText(text, "m.json");
      FAIL("parsed");
    } catch (const DataError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("m.json: malformed JSON " + theirs + ": "));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
      CHECK(std::string(e.what()).find("json.exception") == std::string::npos);
    }
  }
}

TEST_CASE("A raw newline inside a string is reported on the line where the string is, at the newline") {
  // nlohmann itself would say line 2, column 0 once it has read the newline.
  CHECK_THROWS_WITH(core::parseJsonText("{\"name\": \"a\nb\"}", "n.json"),
                    Catch::StartsWith("n.json: malformed JSON at line 1, column 12: ") && Catch::Contains("<U+000A>"));
}

TEST_CASE("A number beyond double range is bad data, not an escaped nlohmann exception") {
  CHECK_THROWS_AS(core::parseJsonText(R"({"cubes": [[1e500, 0, 0]]})", "big.json"), DataError);
  CHECK_THROWS_WITH(core::parseJsonText(R"({"cubes": [[1e500, 0, 0]]})", "big.json"),
                    Catch::StartsWith("big.json: malformed JSON: ") && Catch::Contains("1e500"));
}

TEST_CASE("A file is read whole up to its format's limit, and one byte more is bad data naming the path and the limit") {
  ScratchDir dir;
  const std::string path = dir.file("t.json");
  std::ofstream(path, std::ios::binary) << std::string(1000, 'x');
  CHECK(core::readTextFile(path, 1000) == std::string(1000, 'x'));
  CHECK_THROWS_AS(core::readTextFile(path, 999), DataError);
  CHECK_THROWS_WITH(core::readTextFile(path, 999), path + ": larger than 999 bytes, the most this kind of input may be (docs/formats.md)");
  CHECK_THROWS_WITH(core::readTextFile(path, 512), Catch::Contains("larger than 512 bytes"));
}

TEST_CASE("An endless device is refused once it passes the limit, stated in MiB when it is whole MiB") {
  CHECK_THROWS_WITH(core::readTextFile("/dev/zero", std::uint64_t{1} << 20),
                    "/dev/zero: larger than 1 MiB, the most this kind of input may be (docs/formats.md)");
}

TEST_CASE("A path holding a NUL byte is bad data, not the file named by the text before the NUL") {
  ScratchDir dir;
  const std::string path = dir.file("t.json");
  std::ofstream(path, std::ios::binary) << "{}";
  const std::string withNul = path + std::string("\0.other", 7);
  CHECK_THROWS_AS(core::readTextFile(withNul, 100), DataError);
  CHECK_THROWS_WITH(core::readTextFile(withNul, 100), Catch::Contains("holds a NUL byte") && Catch::Contains("t.json\\x00.other"));
  CHECK_NOTHROW(core::requirePathWithoutNul(path, "here"));
  CHECK_THROWS_WITH(core::requirePathWithoutNul(withNul, "here"), Catch::StartsWith("here: the path '"));
}

TEST_CASE("A missing file and a directory are missing input") {
  ScratchDir dir;
  CHECK_THROWS_AS(core::readTextFile(dir.file("absent.json"), 100), MissingInputError);
  CHECK_THROWS_WITH(core::readTextFile(dir.path().string(), 100), Catch::Contains("is a directory"));
}
