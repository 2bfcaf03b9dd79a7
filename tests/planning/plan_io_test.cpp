#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "core/errors.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/plan_io.hpp"
#include "planning/planner.hpp"

using namespace trussmorph;
using namespace trussmorph::planning;

namespace {

bool sameLocation(const Location& a, const Location& b) { return a == b; }

}  // namespace

TEST_CASE("a plan file reads back to the same plan") {
  const PlanOutcome out = plan(*builtinStructure("G6"), *builtinStructure("G2"));
  REQUIRE(out.status == PlanStatus::ok);
  const std::string path = "plan_io_roundtrip.json";
  writePlan(out.plan, path);
  const Plan back = readPlan(path);
  std::remove(path.c_str());
  REQUIRE(back.source.name == out.plan.source.name);
  REQUIRE(back.source.bars == out.plan.source.bars);
  REQUIRE(back.target.bars == out.plan.target.bars);
  REQUIRE(back.placement == out.plan.placement);
  REQUIRE(back.summary == out.plan.summary);
  REQUIRE(back.moves.size() == out.plan.moves.size());
  for (std::size_t i = 0; i < back.moves.size(); ++i) {
    REQUIRE(back.moves[i].element == out.plan.moves[i].element);
    REQUIRE(back.moves[i].type == out.plan.moves[i].type);
    REQUIRE(sameLocation(back.moves[i].from, out.plan.moves[i].from));
    REQUIRE(sameLocation(back.moves[i].to, out.plan.moves[i].to));
    REQUIRE(back.moves[i].path == out.plan.moves[i].path);
  }
  REQUIRE(checkPlan(back).ok);
}

TEST_CASE("the same inputs give a byte-identical plan file") {
  const PlanOutcome a = plan(*builtinStructure("G4"), *builtinStructure("G1"));
  const PlanOutcome b = plan(*builtinStructure("G4"), *builtinStructure("G1"));
  REQUIRE(toJson(a.plan).dump() == toJson(b.plan).dump());
}

TEST_CASE("a malformed plan names the offending item") {
  const PlanOutcome out = plan(*builtinStructure("G2"), *builtinStructure("G3"));
  nlohmann::json doc = toJson(out.plan);
  SECTION("a path node that is not three integers") {
    doc["moves"][1]["path"][0] = nlohmann::json::array({1, 2});
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("p.json: moves[1].path[0]") &&
                                                          Catch::Contains("array of 3 integers"));
  }
  SECTION("a bar that is not a lattice bar") {
    doc["moves"][0]["to"]["bar"] = nlohmann::json::parse("[[0,0,0],[0,0,2]]");
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("moves[0].to.bar") &&
                                                          Catch::Contains("not a lattice bar"));
  }
  SECTION("an unknown element type") {
    doc["moves"][0]["type"] = "strut";
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("moves[0].type"));
  }
  SECTION("a wrong format tag") {
    doc["format"] = "something.else";
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("expected \"trussmorph.plan\""));
  }
  SECTION("a missing summary field") {
    doc["summary"].erase("cost");
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("summary: missing \"cost\""));
  }
  SECTION("an unknown key") {
    doc["extra"] = 1;
    REQUIRE_THROWS_WITH(planFromJson(doc, "p.json"), Catch::Contains("unknown key \"extra\""));
  }
  SECTION("every failure is a DataError") {
    doc["moves"][0]["element"] = -3;
    REQUIRE_THROWS_AS(planFromJson(doc, "p.json"), DataError);
  }
}
