#include <catch2/catch.hpp>

#include <filesystem>

#include "sweep_test_support.hpp"

using namespace trussmorph::testing;

namespace {

std::string part(const ScratchDir& dir, int i) { return dir.file("runs.shard-" + std::to_string(i) + "-of-3.csv"); }

void runShards(const ScratchDir& dir, const std::string& spec) {
  for (int i = 0; i < 3; ++i) {
    const pid_t pid = spawnTrussmorph({"sweep", spec, "-o", dir.file("runs.csv"), "-q"},
                                      {{"SLURM_ARRAY_TASK_ID", std::to_string(i)}, {"SLURM_ARRAY_TASK_COUNT", "3"}});
    REQUIRE(waitFor(pid) == 0);
  }
}

}  // namespace

TEST_CASE("a sweep run as 3 Slurm array shards and merged equals the unsharded run") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"sweep", kSmall, "-o", dir.file("whole.csv"), "-q"}).status == 0);
  runShards(dir, kSmall);
  for (int i = 0; i < 3; ++i) {
    const auto rows = csvRows(part(dir, i));
    REQUIRE(rows.size() == 1 + 4);
    for (const std::string& id : columnValues(rows, "run_id")) CHECK(std::stoi(id) % 3 == i);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("runs.csv")));
  const CliRun merge = runTrussmorph({"merge", part(dir, 2), part(dir, 0), part(dir, 1), "-o", dir.file("runs.csv")});
  INFO(merge.err);
  REQUIRE(merge.status == 0);
  CHECK_THAT(merge.out, Catch::Contains("12 runs from 3 parts"));
  CHECK(comparableRows(dir.file("runs.csv")) == comparableRows(dir.file("whole.csv")));
  CHECK(std::filesystem::exists(dir.file("runs.meta.json")));
  // --shard wins over the Slurm variables and gives the same part.
  ScratchDir flag;
  REQUIRE(runTrussmorph({"sweep", kSmall, "--shard", "1/3", "-o", flag.file("runs.csv"), "-q"}).status == 0);
  CHECK(comparableRows(flag.file("runs.shard-1-of-3.csv")) == comparableRows(part(dir, 1)));
}

TEST_CASE("merge detects a missing part, a duplicated run and parts of different specs") {
  ScratchDir dir;
  runShards(dir, kSmall);
  const CliRun missing = runTrussmorph({"merge", part(dir, 0), part(dir, 2), "-o", dir.file("m.csv")});
  CHECK(missing.status == 65);
  CHECK_THAT(missing.err, Catch::Contains("4 of 12 runs missing (run_id 1, 4, 7, 10)"));
  const CliRun duplicate = runTrussmorph({"merge", part(dir, 0), part(dir, 1), part(dir, 2), part(dir, 1), "-o", dir.file("m.csv")});
  CHECK(duplicate.status == 65);
  CHECK_THAT(duplicate.err, Catch::Contains("run 1 is in both"));
  ScratchDir other;
  const std::string spec = writeSpec(other, "other.json", {{"pairs", {"G1->G3", "G2->G5", "box:2x2x1->tower:3"}},
                                                           {"robots", {1, 2}}, {"replicates", 2}, {"base_seed", 8}});
  runShards(other, spec);
  const CliRun mixed = runTrussmorph({"merge", part(dir, 0), part(other, 1), part(dir, 2), "-o", dir.file("m.csv")});
  CHECK(mixed.status == 65);
  CHECK_THAT(mixed.err, Catch::Contains("mixed specs") && Catch::Contains("changed: base_seed"));
  CHECK_FALSE(std::filesystem::exists(dir.file("m.csv")));
  const CliRun absent = runTrussmorph({"merge", dir.file("nothing.csv"), "-o", dir.file("m.csv")});
  CHECK(absent.status == 66);
}
