#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "experiments/sweep/grid.hpp"
#include "experiments/sweep/run_record.hpp"
#include "experiments/sweep/shard.hpp"
#include "experiments/sweep/spec.hpp"

using namespace trussmorph::experiments;
using nlohmann::json;

namespace {

SweepSpec parse(const json& doc) { return parseSweepSpec(doc, "s.json", {}); }

std::string errorOf(const json& doc) {
  try {
    parse(doc);
  } catch (const trussmorph::DataError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a sweep expands into runs in the documented order, seeds mixed from base seed and run id") {
  const SweepSpec spec = parse({{"pairs", {"G1->G2", "G3->G4"}},
                                {"policies", {"sequential", "window"}},
                                {"robots", {1, 4}},
                                {"replicates", 2},
                                {"base_seed", 5}});
  const std::vector<SweepRun> runs = expandRuns(spec);
  REQUIRE(runs.size() == 2 * 2 * 2 * 2);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(runs[i].id == i);
    CHECK(runs[i].seed == runSeed(5, i));
  }
  CHECK(runs[1].replicate == 1);
  CHECK(runs[2].robots == 4);
  CHECK(runs[4].policy->name == "window");
  CHECK(runs[8].pair == 1);
  std::set<std::uint64_t> seeds;
  for (const SweepRun& r : runs) seeds.insert(r.seed);
  CHECK(seeds.size() == runs.size());
  CHECK(runSeed(5, 3) != runSeed(6, 3));
  // splitmix64 reference value: the first output of a generator seeded with 0.
  CHECK(runSeed(0, 0) == 0xe220a8397b1dcdafULL);
}

TEST_CASE("sweep pair items: all-builtin, SOURCE->TARGET, objects, random families, generators") {
  const SweepSpec spec = parse({{"pairs",
                                 {"all-builtin", "box:3x3x2->tower:4", json{{"source", "a.json"}, {"target", "G1"}},
                                  "random:cubes=40,count=3,seed=7"}}});
  REQUIRE(spec.pairs.size() == 15 + 1 + 1 + 3);
  CHECK(spec.pairs[0].name() == "G1->G2");
  CHECK(spec.pairs[14].name() == "G5->G6");
  CHECK(spec.pairs[15].name() == "box:3x3x2->tower:4");
  // File references are made absolute and canonical (the same sweep however a path is spelled).
  const std::filesystem::path cwd = std::filesystem::current_path();
  CHECK(spec.pairs[16].source == (cwd / "a.json").string());
  CHECK(spec.pairs[17].name() == "random:cubes=40,seed=7->random:cubes=40,seed=8");
  CHECK(spec.pairs[19].source == "random:cubes=40,seed=11");
  const SweepSpec relative = parseSweepSpec({{"pairs", {"sub/a.json->G1"}}}, "d/s.json", "d");
  CHECK(relative.pairs[0].source == (cwd / "d" / "sub" / "a.json").string());
}

TEST_CASE("the canonical spec parses back to the same spec and id, any change changes the id") {
  const SweepSpec spec = parse({{"pairs", {"all-builtin"}},
                                {"robots", {1, 2}},
                                {"timings", {{{"name", "slow"}, {"set", {{"grip_s", 3}}}}}}});
  const SweepSpec again = parse(toJson(spec));
  CHECK(toJson(again) == toJson(spec));
  CHECK(specId(again) == specId(spec));
  CHECK(specId(spec).size() == 16);
  json changed = toJson(spec);
  changed["robots"] = {1, 3};
  CHECK(specId(parse(changed)) != specId(spec));
}

TEST_CASE("a bad sweep spec is a DataError naming the file, the item and the reason") {
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"robot", {1}}}), Catch::Contains("s.json: unknown key 'robot'"));
  CHECK_THAT(errorOf({{"robots", {1}}}), Catch::Contains("missing \"pairs\""));
  CHECK_THAT(errorOf({{"pairs", {"G1"}}}), Catch::Contains("pairs[0]") && Catch::Contains("SOURCE->TARGET"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"robots", {1, 0}}}), Catch::Contains("robots[1]"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"robots", {"2"}}}), Catch::Contains("robots[0]: expected a non-negative"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"policies", {"fastest"}}}),
             Catch::Contains("policies[0]") && Catch::Contains("unknown policy"));
  CHECK_THAT(errorOf({{"pairs", {"box:3x3->G1"}}}), Catch::Contains("pairs[0]") && Catch::Contains("box:WxDxH"));
  CHECK_THAT(errorOf({{"pairs", {"random:cubes=4,count=2,seed=x"}}}), Catch::Contains("pairs[0]"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"timings", {{{"name", "t"}, {"set", {{"grip", 1}}}}}}}),
             Catch::Contains("timings[0].set") && Catch::Contains("unknown timing key 'grip'"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"timings", {{{"name", "t"}, {"set", {{"grip_s", -1}}}}}}}),
             Catch::Contains("grip_s"));
  CHECK_THAT(errorOf({{"pairs", {"G1->G2"}}, {"timings", {{{"name", "t"}}, {{"name", "t"}}}}}),
             Catch::Contains("duplicate name 't'"));
  CHECK_THAT(errorOf(json::array()), Catch::Contains("expected a JSON object"));
}

TEST_CASE("shards: I/N, Slurm array variables, part file names") {
  const Shard s = parseShard("1/3");
  CHECK(s.contains(4));
  CHECK_FALSE(s.contains(3));
  CHECK_THROWS_AS(parseShard("3/3"), trussmorph::UsageError);
  CHECK_THROWS_AS(parseShard("1"), trussmorph::UsageError);
  const auto env = [](std::map<std::string, const char*> vars) {
    return [vars](const char* name) -> const char* {
      const auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second;
    };
  };
  CHECK_FALSE(shardFromSlurm(env({})).has_value());
  const auto slurm = shardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  REQUIRE(slurm.has_value());
  CHECK((slurm->index == 2 && slurm->count == 4));
  const auto shifted = shardFromSlurm(
      env({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"}}));
  CHECK(shifted->index == 2);
  CHECK_THROWS_AS(shardFromSlurm(env({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "3"}})),
                  trussmorph::UsageError);
  CHECK(partPath("out/runs.csv", Shard{}) == "out/runs.csv");
  CHECK(partPath("out/runs.csv", Shard{1, 3}) == "out/runs.shard-1-of-3.csv");
}

TEST_CASE("runs.csv columns are unique snake_case, run_id and spec_id first") {
  const trussmorph::core::CsvRecord& columns = runHeader();
  REQUIRE(columns.size() > 40);
  CHECK(columns[0] == "run_id");
  CHECK(columns[1] == "spec_id");
  CHECK(std::set<std::string>(columns.begin(), columns.end()).size() == columns.size());
  for (const std::string& c : columns) {
    INFO(c);
    CHECK(c.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos);
  }
  for (const char* c : {"makespan_s", "plan_wall_s", "sim_wall_s", "status", "trussmorph_version", "grip_s",
                        "action_grip_s", "mean_utilisation", "robots_carrying", "events", "moving", "seed"}) {
    CHECK(std::find(columns.begin(), columns.end(), c) != columns.end());
  }
}
