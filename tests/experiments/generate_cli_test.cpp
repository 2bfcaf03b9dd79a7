#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "planning/generate.hpp"
#include "planning/structure_io.hpp"
#include "tests/experiments/run_cli.hpp"

using namespace trussmorph;
using namespace trussmorph::testing;
namespace fs = std::filesystem;

namespace {

const std::string kBadData = std::string(TRUSSMORPH_TEST_DATA) + "/bad/";

// The fixtures under tests/data/bad, plus one path that does not exist.
std::vector<std::string> badStructureFiles() {
  std::vector<std::string> files{kBadData + "missing.json"};
  for (const auto& entry : fs::directory_iterator(kBadData)) {
    if (entry.path().filename() != "expected.json") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("generate box writes a structure file that loads back as that box, with a one-line summary") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"generate", "box", "3x2x2", "-o", dir.file("box.json")});
  REQUIRE(run.status == 0);
  CHECK(run.err.empty());
  CHECK(run.out == "box-3x2x2: 127 bars (75 sides, 52 diagonals) written to " + dir.file("box.json") + "\n");
  const planning::Structure back = planning::loadStructure(dir.file("box.json"));
  CHECK(back.name == "box-3x2x2");
  CHECK(back.bars == planning::generateBox(3, 2, 2).bars);
}

TEST_CASE("generate writes the structure file text to stdout without -o or with -o -") {
  const std::string expected = planning::structureText(planning::generateTower(4));
  for (const std::vector<std::string>& args : {std::vector<std::string>{"generate", "tower", "4"},
                                                std::vector<std::string>{"generate", "tower", "4", "-o", "-"}}) {
    const CliRun run = runTrussmorph(args);
    CHECK(run.status == 0);
    CHECK(run.out == expected);
    CHECK(run.err.empty());
  }
}

TEST_CASE("generate random writes the seeded polycube under its name") {
  const CliRun run = runTrussmorph({"generate", "random", "--cubes", "40", "--seed", "7"});
  REQUIRE(run.status == 0);
  const nlohmann::json doc = nlohmann::json::parse(run.out);
  CHECK(doc["name"] == "random-40-s7");
  CHECK(planning::structureFromJson(doc, "stdout").bars == planning::generateRandomPolycube(40, 7).bars);
}

TEST_CASE("Bad generate usage exits with status 64 and a message, and writes no file") {
  ScratchDir dir;
  const std::string out = dir.file("out.json");
  const std::vector<std::vector<std::string>> usages{
      {"generate"},
      {"generate", "sphere", "3"},
      {"generate", "box"},
      {"generate", "box", "3x2"},
      {"generate", "box", "3x2x2x1"},
      {"generate", "box", "3xx2"},
      {"generate", "box", "ax2x2"},
      {"generate", "box", "0x2x2"},
      {"generate", "box", "3x2x2", "--seed", "4"},
      {"generate", "box", "99999999999x1x1"},
      {"generate", "tower", "-1"},
      {"generate", "tower", "2", "3"},
      {"generate", "random"},
      {"generate", "random", "5", "--cubes", "5"},
      {"generate", "random", "--cubes", "0"},
      {"generate", "random", "--cubes", "5", "--seed", "-3"},
      {"generate", "random", "--cubes", "5", "--colour", "red"},
  };
  for (std::vector<std::string> args : usages) {
    args.insert(args.end(), {"-o", out});
    const CliRun run = runTrussmorph(args);
    INFO(args[1] << (args.size() > 3 ? " " + args[2] : "") << ": " << run.err);
    CHECK(run.status == 64);
    CHECK_THAT(run.err, Catch::StartsWith("trussmorph generate: "));
    CHECK(run.out.empty());
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("generate into a missing directory exits with status 73 naming the path") {
  ScratchDir dir;
  const std::string out = dir.file("no-such-dir/out.json");
  const CliRun run = runTrussmorph({"generate", "tower", "3", "-o", out});
  CHECK(run.status == 73);
  CHECK_THAT(run.err, Catch::Contains(out));
  CHECK(run.out.empty());
}

TEST_CASE("plan rejects each bad structure file with its loading error and exit status, and writes no plan", "[plan]") {
  ScratchDir dir;
  const std::string out = dir.file("plan.json");
  for (const std::string& file : badStructureFiles()) {
    INFO(file);
    std::string message;
    int status = 0;
    try {
      planning::loadStructure(file);
    } catch (const Error& e) {
      message = e.what();
      status = e.exitCode();
    }
    REQUIRE((status == 65 || status == 66));
    const CliRun run = runTrussmorph({"plan", file, "G1", "-o", out});
    CHECK(run.status == status);
    CHECK(run.err == "trussmorph plan: " + message + "\n");
    CHECK_THAT(run.err, Catch::Contains(file));
    CHECK_FALSE(fs::exists(out));
  }
}
