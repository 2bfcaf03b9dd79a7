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

namespace {

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("analyse --json reports the reaction balancing the load and writes one forces row per bar", "[mechanics]") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"analyse", "G2", "--json", "--load", "1,1,2:0,0,-100", "--forces", dir.file("f.csv")});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["mechanism"] == false);
  CHECK(doc["bars"] == 83);
  for (int i = 0; i < 3; ++i) {
    CHECK(doc["reaction_N"][i].get<double>() == Approx(-doc["total_load_N"][i].get<double>()).margin(1e-9));
  }
  CHECK(doc["max_utilisation"].get<double>() > 0);
  CHECK(doc["worst_bar"].is_string());
  CHECK(doc["max_deflection_m"].get<double>() > 0);
  const std::string csv = readWholeFile(dir.file("f.csv"));
  CHECK(csv.rfind("ax,ay,az,bx,by,bz,type,length_m,axial_N,moment_Nm,utilisation\n", 0) == 0);
  CHECK(lines(csv) == 84);
}

TEST_CASE("a single post is a mechanism in pin (status 1, the moving node named) and a cantilever in frame", "[mechanics]") {
  const CliRun pin = runTrussmorph({"analyse", kTestData + "/post.json", "--model", "pin"});
  CHECK(pin.status == 1);
  CHECK_THAT(pin.out, Catch::Contains("mechanism   yes: a zero-energy mode moves (0,0,1)"));
  const CliRun frame = runTrussmorph({"analyse", kTestData + "/post.json", "--json"});
  CHECK(frame.status == 0);
  CHECK(nlohmann::json::parse(frame.out)["mechanism"] == false);
}

TEST_CASE("the printed mechanics parameters are a mechanics file that reads back to the same values", "[mechanics]") {
  ScratchDir dir;
  const CliRun first = runTrussmorph({"analyse", "--print-mechanics", "--set", "wall_m=0.003"});
  REQUIRE(first.status == 0);
  CHECK_THAT(first.out, Catch::Contains("area_m2 = ") && Catch::Contains("second_moment_m4 = ") &&
                            Catch::Contains("side_length_m = 0.3"));
  std::ofstream(dir.file("m.ini")) << first.out;
  const CliRun again = runTrussmorph({"check", "--print-mechanics", "--mechanics", dir.file("m.ini")});
  REQUIRE(again.status == 0);
  CHECK(again.out == first.out);
}

TEST_CASE("bad mechanics files and values exit 65 naming the file, the key and the reason, and write nothing", "[mechanics]") {
  ScratchDir dir;
  std::ofstream(dir.file("bad.ini")) << "youngs_modulus_pa = -3\n";
  const CliRun bad = runTrussmorph({"analyse", "G1", "--mechanics", dir.file("bad.ini"), "--forces", dir.file("f.csv")});
  CHECK(bad.status == 65);
  CHECK_THAT(bad.err, Catch::Contains("bad.ini: youngs_modulus_pa = -3: must be greater than 0"));
  CHECK_FALSE(std::filesystem::exists(dir.file("f.csv")));
  std::ofstream(dir.file("unknown.ini")) << "colour = red\n";
  const CliRun unknown = runTrussmorph({"analyse", "G1", "--mechanics", dir.file("unknown.ini")});
  CHECK(unknown.status == 65);
  CHECK_THAT(unknown.err, Catch::Contains("unknown.ini: unknown mechanics key 'colour'"));
  const CliRun set = runTrussmorph({"analyse", "G1", "--set", "wall_m=0.5"});
  CHECK(set.status == 65);
  CHECK_THAT(set.err, Catch::Contains("--set: wall_m = 0.5: must be less than half of outer_diameter_m"));
  CHECK(runTrussmorph({"analyse", "G1", "--mechanics", dir.file("missing.ini")}).status == 66);
  CHECK(runTrussmorph({"analyse", "G1", "--model", "truss"}).status == 64);
  CHECK(runTrussmorph({"analyse", "G1", "--load", "1,1:0,0,1"}).status == 64);
  const CliRun offNode = runTrussmorph({"analyse", "G1", "--load", "9,9,9:0,0,1"});
  CHECK(offNode.status == 65);
  CHECK_THAT(offNode.err, Catch::Contains("(9,9,9): not a node of the structure"));
}

TEST_CASE("check --structural writes one steps.csv row per detach and attach and names the worst step", "[mechanics]") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G4", "-o", dir.file("plan.json")}).status == 0);
  const CliRun run = runTrussmorph({"check", dir.file("plan.json"), "--structural", "--steps", dir.file("steps.csv")});
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("worst       step "));
  const std::string steps = readWholeFile(dir.file("steps.csv"));
  CHECK(steps.rfind("step,move,event,bars,mechanism,max_utilisation,worst_bar,max_deflection_m\n0,,start,83,0,", 0) == 0);
  // The header, the source, then a row per detach (a move from a bar) and per attach (a move to a bar).
  const nlohmann::json plan = nlohmann::json::parse(readWholeFile(dir.file("plan.json")));
  std::size_t changes = 0;
  for (const auto& m : plan["moves"]) {
    changes += m["from"].contains("bar") ? 1 : 0;
    changes += m["to"].contains("bar") ? 1 : 0;
  }
  CHECK(lines(steps) == 1 + 1 + changes);
  // With the robots from a trace: the same number of steps, the robots' weight on top.
  REQUIRE(runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "2", "--trace", dir.file("trace.csv")}).status == 0);
  const CliRun traced = runTrussmorph({"check", dir.file("plan.json"), "--structural", "--trace", dir.file("trace.csv"),
                                       "--steps", dir.file("traced.csv")});
  INFO(traced.err);
  REQUIRE(traced.status == 0);
  CHECK_THAT(traced.out, Catch::Contains("robots from the trace"));
  CHECK(lines(readWholeFile(dir.file("traced.csv"))) == lines(steps));
  // The pin model: a bar attached by one end swings, so mechanisms show up (status 1).
  const CliRun pin = runTrussmorph({"check", dir.file("plan.json"), "--structural", "--model", "pin", "--steps", dir.file("pin.csv")});
  CHECK(pin.status == 1);
  CHECK_THAT(pin.out, Catch::Contains(": mechanism, a zero-energy mode moves"));
}

TEST_CASE("plan --structural writes an order that check --structural accepts, or refuses naming the blocking element",
          "[mechanics]") {
  ScratchDir dir;
  // G4 -> G6: the plain greedy order has steps over the hub limit (check exits 1); the structural
  // default order none.
  REQUIRE(runTrussmorph({"plan", "G4", "G6", "--order", "greedy", "-o", dir.file("plain.json")}).status == 0);
  CHECK(runTrussmorph({"check", dir.file("plain.json"), "--structural", "--steps", dir.file("plain.csv")}).status == 1);
  const CliRun planned = runTrussmorph({"plan", "G4", "G6", "--structural", "-o", dir.file("sound.json")});
  INFO(planned.err);
  REQUIRE(planned.status == 0);
  CHECK_THAT(planned.out, Catch::Contains("every intermediate state sound (frame model)"));
  const CliRun checked = runTrussmorph({"check", dir.file("sound.json"), "--structural", "--steps", dir.file("sound.csv")});
  CHECK(checked.status == 0);
  CHECK_THAT(checked.out, Catch::Contains("over limit  0 steps"));
  // Under pin no order stands: exit 1, the reason on stderr, no plan file.
  const CliRun pin = runTrussmorph({"plan", "G1", "G6", "--structural", "--model", "pin", "-o", dir.file("pin.json")});
  CHECK(pin.status == 1);
  CHECK_THAT(pin.err, Catch::Contains("standing after") && Catch::Contains("first blocking element") &&
                          Catch::Contains("would be a mechanism"));
  CHECK_FALSE(std::filesystem::exists(dir.file("pin.json")));
}
