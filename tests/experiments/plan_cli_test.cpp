#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::kTestData;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::runTrussmorph;
using trussmorph::testing::ScratchDir;

TEST_CASE("plan writes a plan file that check accepts") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"plan", "G1", "G3", "-o", dir.file("plan.json")});
  INFO(run.err);
  REQUIRE(run.status == 0);
  REQUIRE_THAT(run.out, Catch::Contains("plan        G1 -> G3") && Catch::Contains("matching optimum"));
  REQUIRE(run.err.empty());
  const CliRun check = runTrussmorph({"check", dir.file("plan.json")});
  REQUIRE(check.status == 0);
  REQUIRE_THAT(check.out, Catch::Contains(": ok"));
}

TEST_CASE("planning twice gives byte-identical plan files") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G5", "G2", "-o", dir.file("a.json")}).status == 0);
  REQUIRE(runTrussmorph({"plan", "G5", "G2", "-o", dir.file("b.json")}).status == 0);
  REQUIRE(readWholeFile(dir.file("a.json")) == readWholeFile(dir.file("b.json")));
}

TEST_CASE("check reports the first violated invariant of a tampered plan with status 1") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G2", "G4", "-o", dir.file("plan.json")}).status == 0);
  auto doc = nlohmann::json::parse(readWholeFile(dir.file("plan.json")));
  doc["moves"][0]["path"].push_back(nlohmann::json::array({50, 50, 0}));
  std::ofstream(dir.file("bad.json")) << doc.dump();
  const CliRun check = runTrussmorph({"check", dir.file("bad.json")});
  REQUIRE(check.status == 1);
  REQUIRE_THAT(check.out, Catch::Contains("move 0:") && Catch::Contains("invalid"));
}

TEST_CASE("check names the file and item of a malformed plan, with status 65") {
  ScratchDir dir;
  std::ofstream(dir.file("broken.json")) << R"({"format": "trussmorph.plan", "version": 2, "source": 3})";
  const CliRun check = runTrussmorph({"check", dir.file("broken.json")});
  REQUIRE(check.status == 65);
  REQUIRE_THAT(check.err, Catch::Contains("broken.json") && Catch::Contains("source"));
  std::ofstream(dir.file("syntax.json")) << "{\n  \"format\": \n";
  const CliRun syntax = runTrussmorph({"check", dir.file("syntax.json")});
  REQUIRE(syntax.status == 65);
  REQUIRE_THAT(syntax.err, Catch::Contains("syntax.json") && Catch::Contains("line 3"));
}

TEST_CASE("check of a missing plan file exits 66") {
  const CliRun check = runTrussmorph({"check", "/nonexistent/plan.json"});
  REQUIRE(check.status == 66);
  REQUIRE_THAT(check.err, Catch::Contains("/nonexistent/plan.json"));
}

TEST_CASE("a pair with no valid order exits 1 with the reason and writes no plan") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"plan", kTestData + "/one-bar.json", kTestData + "/post.json", "-o", dir.file("p.json")});
  REQUIRE(run.status == 1);
  REQUIRE_THAT(run.err, Catch::Contains("no valid order") && Catch::Contains("first blocking element 0"));
  REQUIRE_FALSE(std::filesystem::exists(dir.file("p.json")));
}

TEST_CASE("plan usage errors exit 64 with a message") {
  const CliRun missing = runTrussmorph({"plan", "G1"});
  REQUIRE(missing.status == 64);
  REQUIRE_THAT(missing.err, Catch::Contains("missing target"));
  const CliRun matcher = runTrussmorph({"plan", "G1", "G2", "--matcher", "fastest"});
  REQUIRE(matcher.status == 64);
  REQUIRE_THAT(matcher.err, Catch::Contains("--matcher"));
  const CliRun unknown = runTrussmorph({"plan", "G1", "G2", "--frobnicate"});
  REQUIRE(unknown.status == 64);
  const CliRun command = runTrussmorph({"replan"});
  REQUIRE(command.status == 64);
  REQUIRE_THAT(command.err, Catch::Contains("unknown command 'replan'"));
}

TEST_CASE("the baseline matcher gives the same placement, split and matching optimum as the default") {
  const CliRun pruned = runTrussmorph({"plan", "G3", "G6"});
  const CliRun baseline = runTrussmorph({"plan", "G3", "G6", "--matcher", "baseline"});
  REQUIRE(pruned.status == 0);
  REQUIRE(baseline.status == 0);
  // The pairs may differ between equal optima, and with them the move order; these may not.
  const std::vector<std::pair<std::string, char>> fields{{"placement ", '\n'}, {"kept ", ','}, {"(matching optimum ", ')'}};
  for (const std::pair<std::string, char>& field : fields) {
    auto line = [&](const std::string& out) {
      const std::size_t at = out.find(field.first);
      REQUIRE(at != std::string::npos);
      return out.substr(at, out.find(field.second, at) - at);
    };
    INFO(field.first);
    REQUIRE(line(pruned.out) == line(baseline.out));
  }
}

TEST_CASE("the main job prints every built-in pair beside the paper, all checked") {
  ScratchDir dir;
  const CliRun demo = runTrussmorph({"demo", "--out", dir.file("results")});
  INFO(demo.out);
  REQUIRE(demo.status == 0);
  REQUIRE_THAT(demo.out, Catch::Contains("the paper") && Catch::Contains("reconstructed structures"));
  // A row per pair: the paper's columns | the optimum | one block per order (the default first) | plan ms.
  std::size_t rows = 0;
  std::istringstream lines(demo.out.substr(0, demo.out.find("Makespan")));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("G", 0) != 0 || line.find("->") == std::string::npos) continue;
    ++rows;
    INFO(line);
    const std::size_t first = line.find('|');
    const std::size_t second = line.find('|', first + 1);
    REQUIRE(second != std::string::npos);
    CHECK_THAT(line.substr(second, line.find('|', second + 1) - second), !Catch::Contains("refused"));
    CHECK_THAT(line, !Catch::Contains("(no run)"));
  }
  REQUIRE(rows == 15);
  REQUIRE_THAT(demo.out, Catch::Contains("G1->G2          68     418       0"));
}
