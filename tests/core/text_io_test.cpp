#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/text_io.hpp"

using namespace trussmorph;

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
