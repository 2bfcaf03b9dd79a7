#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/ostream_sink.h>

#include "core/errors.hpp"
#include "planning/builtin.hpp"
#include "planning/generate.hpp"
#include "planning/log.hpp"
#include "planning/structure_io.hpp"
#include "tests/experiments/run_cli.hpp"

using namespace trussmorph;
using namespace trussmorph::planning;
namespace fs = std::filesystem;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::ScratchDir;

namespace {

const std::string kBadData = std::string(TRUSSMORPH_TEST_DATA) + "/bad/";

std::vector<std::string> entries(const ScratchDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t countOfType(const Structure& s, BarType type) {
  return static_cast<std::size_t>(
      std::count_if(s.bars.begin(), s.bars.end(), [&](const Bar& b) { return typeOf(b) == type; }));
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The message and exit code of the error loading `nameOrPath` throws; fails the test if none.
struct LoadFailure {
  int status = 0;
  std::string message;
};
LoadFailure loadFailure(const std::string& nameOrPath) {
  try {
    loadStructure(nameOrPath);
  } catch (const Error& e) {
    return {e.exitCode(), e.what()};
  }
  FAIL("loading " << nameOrPath << " succeeded");
  return {};
}

Structure parse(const std::string& text) { return structureFromJson(nlohmann::json::parse(text), "inline.json"); }

}  // namespace

TEST_CASE("Built-in structures G1 to G5 have 52 sides and 31 diagonals, G6 has 46 and 29, and all are valid") {
  REQUIRE(builtinNames() == std::vector<std::string>{"G1", "G2", "G3", "G4", "G5", "G6"});
  for (const std::string& name : builtinNames()) {
    INFO(name);
    const Structure s = loadStructure(name);
    CHECK(s.name == name);
    const bool slab = name == "G6";
    CHECK(countOfType(s, BarType::side) == (slab ? 46u : 52u));
    CHECK(countOfType(s, BarType::diagonal) == (slab ? 29u : 31u));
    CHECK(s.bars.size() == (slab ? 75u : 83u));
    CHECK_NOTHROW(validate(s, name));
  }
}

TEST_CASE("A built-in name takes precedence over a file of the same name") {
  ScratchDir dir;
  writeText(dir.file("G2"), R"({"cubes": [[0, 0, 0]]})");
  const fs::path previous = fs::current_path();
  fs::current_path(dir.path());
  const Structure s = loadStructure("G2");
  fs::current_path(previous);
  CHECK(s.bars == builtinStructure("G2")->bars);
}

TEST_CASE("A structure written to a file reads back with the same name and identical bars in order") {
  ScratchDir dir;
  for (const Structure& original : {*builtinStructure("G4"), generateRandomPolycube(60, 3)}) {
    const std::string path = dir.file(original.name + ".json");
    writeStructure(original, path);
    const Structure back = loadStructure(path);
    CHECK(back.name == original.name);
    CHECK(back.bars == original.bars);
  }
}

TEST_CASE("Writing the same structure twice gives the same bytes, one bar per line") {
  ScratchDir dir;
  const Structure s = generateBox(2, 1, 1);
  writeStructure(s, dir.file("a.json"));
  writeStructure(generateBox(2, 1, 1), dir.file("b.json"));
  const std::string text = readWholeFile(dir.file("a.json"));
  CHECK(text == readWholeFile(dir.file("b.json")));
  CHECK(text.starts_with("{\n  \"name\": \"box-2x1x1\",\n  \"bars\": [\n    [[0,0,0],[1,0,0]],\n"));
  CHECK(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) == s.bars.size() + 5);
}

TEST_CASE("The structure file text is the same document as toJson") {
  const Structure s = *builtinStructure("G1");
  CHECK(nlohmann::json::parse(structureText(s)) == toJson(s));
  CHECK(structureFromJson(toJson(s), "g1.json").bars == s.bars);
}

TEST_CASE("Cubes and listed bars combine: the cubes' bars first in cube order, then new listed bars") {
  const Structure s = parse(R"({"name": "mixed", "cubes": [[0, 0, 0], [1, 0, 0]],
                                "bars": [[[0, 0, 1], [0, 0, 2]], [[0, 0, 2], [1, 1, 3]]]})");
  const std::vector<Node> cubes{{0, 0, 0}, {1, 0, 0}};
  std::vector<Bar> expected = fromCubes("", cubes).bars;
  expected.push_back(*makeBar({0, 0, 1}, {0, 0, 2}));
  expected.push_back(*makeBar({0, 0, 2}, {1, 1, 3}));
  CHECK(s.name == "mixed");
  CHECK(s.bars == expected);
  CHECK(typeOf(s.bars.back()) == BarType::body);
}

TEST_CASE("A bar listed twice, reversed, or also a cube bar is kept once, and the repeat is logged at debug level") {
  std::ostringstream log;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  spdlog::logger& logger = planningLog();
  const auto previousLevel = logger.level();
  const std::vector<spdlog::sink_ptr> previousSinks = logger.sinks();
  logger.sinks() = {sink};
  logger.set_level(spdlog::level::debug);
  const Structure s = parse(R"({"cubes": [[0, 0, 0]],
                                "bars": [[[0, 0, 1], [0, 0, 2]], [[0, 0, 2], [0, 0, 1]], [[1, 0, 0], [0, 0, 0]]]})");
  logger.flush();
  logger.sinks() = previousSinks;
  logger.set_level(previousLevel);

  CHECK(s.bars.size() == 19);
  CHECK(s.bars.back() == *makeBar({0, 0, 1}, {0, 0, 2}));
  const std::string text = log.str();
  CHECK(text.find("bars[1] (0,0,1)-(0,0,2) repeats bars[0]") != std::string::npos);
  CHECK(text.find("bars[2] (0,0,0)-(1,0,0) repeats a bar of the cubes") != std::string::npos);
}

TEST_CASE("A structure's name defaults to the file's stem") {
  ScratchDir dir;
  writeText(dir.file("my-tower.json"), R"({"cubes": [[0, 0, 0], [0, 0, 1]]})");
  CHECK(loadStructure(dir.file("my-tower.json")).name == "my-tower");
}

TEST_CASE("Every bad structure file is rejected with one line naming the file, the item and the reason") {
  const nlohmann::json expected = nlohmann::json::parse(readWholeFile(kBadData + "expected.json"));
  for (const auto& [file, expectation] : expected.items()) {
    INFO(file);
    const LoadFailure failure = loadFailure(kBadData + file);
    CHECK(failure.status == expectation["status"].get<int>());
    CHECK(failure.message.find(kBadData + file) != std::string::npos);
    CHECK(failure.message.find('\n') == std::string::npos);
    for (const auto& fragment : expectation["says"]) {
      CHECK_THAT(failure.message, Catch::Contains(fragment.get<std::string>()));
    }
  }
}

TEST_CASE("Every fixture under tests/data/bad has an expectation") {
  const nlohmann::json expected = nlohmann::json::parse(readWholeFile(kBadData + "expected.json"));
  for (const auto& entry : fs::directory_iterator(kBadData)) {
    const std::string name = entry.path().filename().string();
    if (name == "expected.json") continue;
    INFO(name);
    CHECK(expected.contains(name));
  }
}

TEST_CASE("A directory given as a structure file is missing input naming the path") {
  ScratchDir dir;
  const LoadFailure failure = loadFailure(dir.path().string());
  CHECK(failure.status == 66);
  CHECK_THAT(failure.message, Catch::Contains(dir.path().string()));
}

TEST_CASE("Documents of the wrong shape are DataError, never another exception") {
  const std::vector<std::string> documents{
      "null", "5", "\"G1\"", "{}", "{\"cubes\": 5}", "{\"cubes\": {}}", "{\"cubes\": [5]}",
      "{\"cubes\": [[0,0]]}", "{\"cubes\": [[0,0,0,0]]}", "{\"cubes\": [[\"a\",0,0]]}", "{\"cubes\": [[null,0,0]]}",
      "{\"cubes\": [[0,0,-1]]}", "{\"cubes\": [[-2147483648,0,0]]}", "{\"cubes\": [[1e20,0,0]]}",
      "{\"cubes\": [[0,0,0]], \"bars\": 1}", "{\"bars\": [[[0,0,0]]]}", "{\"bars\": [[0,0,0]]}",
      "{\"bars\": [[[0,0,0],[0,0,0]]]}", "{\"bars\": [[[0,0,0],[0,-2,0]]]}", "{\"bars\": [[[0,0,5],[0,0,6]]]}",
      "{\"bars\": []}", "{\"name\": null, \"cubes\": [[0,0,0]]}", "{\"name\": \"\", \"cubes\": [[0,0,0]]}",
      "{\"name\": [\"G1\"], \"cubes\": [[0,0,0]]}", "{\"cubes\": [[0,0,0]], \"extra\": 1}"};
  for (const std::string& document : documents) {
    INFO(document);
    CHECK_THROWS_AS(parse(document), DataError);
    CHECK_THROWS_WITH(parse(document), Catch::StartsWith("inline.json: "));
  }
}

TEST_CASE("Writing a structure onto a directory is an OutputError and leaves no temporary file") {
  ScratchDir dir;
  fs::create_directories(dir.file("a-directory"));
  CHECK_THROWS_AS(writeStructure(*builtinStructure("G1"), dir.file("a-directory")), OutputError);
  CHECK(entries(dir) == std::vector<std::string>{"a-directory"});
  CHECK(fs::is_empty(dir.file("a-directory")));
}
