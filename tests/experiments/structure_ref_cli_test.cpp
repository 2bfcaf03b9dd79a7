#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::runTrussmorph;
using trussmorph::testing::ScratchDir;

namespace {

const std::string kData = std::string(TRUSSMORPH_TEST_DATA) + "/";

}  // namespace

TEST_CASE("plan takes a generator reference beside a built-in name, and the plan it writes checks") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"plan", "box:3x3x2", "G6", "-o", dir.file("plan.json")});
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("box-3x3x2 -> G6"));
  CHECK(runTrussmorph({"check", dir.file("plan.json")}).status == 0);
}

TEST_CASE("a generator reference and the file generate writes for it give the same plan") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"generate", "tower", "3", "-o", dir.file("tower.json")}).status == 0);
  REQUIRE(runTrussmorph({"plan", "tower:3", "box:2x1x1", "-o", dir.file("a.json")}).status == 0);
  REQUIRE(runTrussmorph({"plan", dir.file("tower.json"), "box:2x1x1", "-o", dir.file("b.json")}).status == 0);
  CHECK(readWholeFile(dir.file("a.json")) == readWholeFile(dir.file("b.json")));
}

TEST_CASE("simulate takes the same references as plan") {
  const CliRun run = runTrussmorph({"simulate", "random:cubes=6,seed=3", "box:2x2x1", "--robots", "2"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("makespan"));
}

TEST_CASE("generate box WxDxH and generate box:WxDxH are one grammar and write the same bytes") {
  const CliRun spaced = runTrussmorph({"generate", "box", "3x2x2"});
  const CliRun joined = runTrussmorph({"generate", "box:3x2x2"});
  REQUIRE(spaced.status == 0);
  REQUIRE(joined.status == 0);
  CHECK(spaced.out == joined.out);
  CHECK(runTrussmorph({"generate", "random", "--cubes", "9", "--seed", "4"}).out ==
        runTrussmorph({"generate", "random:cubes=9,seed=4"}).out);
}

TEST_CASE("a malformed reference on the command line exits 64 naming the argument and the reason") {
  const std::vector<std::vector<std::string>> usages = {
      {"plan", "box:3x3", "G6"}, {"plan", "G1", "tower:0"}, {"simulate", "random:cubes=4", "G1", "--robots", "1"}};
  for (const auto& args : usages) {
    INFO(args[1] << " " << args[2]);
    const CliRun run = runTrussmorph(args);
    CHECK(run.status == 64);
    CHECK_THAT(run.err, Catch::StartsWith("trussmorph " + args[0] + ": ") &&
                            (Catch::Contains("source: '") || Catch::Contains("target: '")));
    CHECK(run.out.empty());
  }
}

TEST_CASE("a missing structure file exits 66 and a malformed one 65, naming the file") {
  const CliRun missing = runTrussmorph({"plan", kData + "no-such.json", "G1"});
  CHECK(missing.status == 66);
  CHECK_THAT(missing.err, Catch::Contains("no-such.json"));
  const CliRun malformed = runTrussmorph({"plan", "G1", kData + "bad/malformed.json"});
  CHECK(malformed.status == 65);
  CHECK_THAT(malformed.err, Catch::Contains("malformed.json"));
}
