#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "sweep_test_support.hpp"

using namespace trussmorph::testing;
using nlohmann::json;

namespace {

// Long enough on one thread to be killed midway (about a second in Release), with failing runs.
json killSpec() {
  return {{"pairs", {"G1->G2", "G1->G3", "G2->G4", "no-such-file.json->G1"}},
          {"robots", {1, 2}},
          {"replicates", 4}};
}

// Kills a one-thread sweep with `signal` once a row is on disk, resumes it with two threads, and
// compares with an uninterrupted run.
void killAndResume(int signal) {
  ScratchDir dir;
  const std::string spec = writeSpec(dir, "kill.json", killSpec());
  REQUIRE(runTrussmorph({"sweep", spec, "-o", dir.file("whole/runs.csv"), "-q"}).status == 0);
  const std::string out = dir.file("killed/runs.csv");
  const pid_t pid = spawnTrussmorph({"sweep", spec, "-o", out, "-j", "1"});
  const bool started = waitForRows(out + ".partial", 1, std::chrono::seconds(120));
  ::kill(pid, signal);
  CHECK(waitFor(pid) == 128 + signal);
  REQUIRE(started);
  REQUIRE_FALSE(std::filesystem::exists(out));  // killed before the end
  const std::size_t kept = csvRows(out + ".partial").size() - 1;
  INFO("rows kept after the kill: " << kept);
  CHECK(kept >= 1);
  CHECK(kept < 32);
  const CliRun resumed = runTrussmorph({"sweep", spec, "-o", out, "-j", "2", "--resume", "-q"});
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Catch::Contains(std::to_string(kept) + " resumed)"));
  const auto whole = comparableRows(dir.file("whole/runs.csv"));
  const auto again = comparableRows(out);
  REQUIRE(again.size() == whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    INFO("row " << i);
    CHECK(again[i] == whole[i]);
  }
  CHECK_FALSE(std::filesystem::exists(out + ".partial"));
  CHECK(json::parse(readWholeFile(dir.file("killed/runs.meta.json")))["resumed"].size() == 1);
}

}  // namespace

TEST_CASE("a sweep killed with SIGKILL midway resumes to the uninterrupted result, row for row") {
  killAndResume(SIGKILL);
}

TEST_CASE("a sweep interrupted with SIGINT midway resumes to the uninterrupted result, row for row") {
  killAndResume(SIGINT);
}

TEST_CASE("resume drops a torn last row, keeps unsorted rows and reruns only what is missing") {
  ScratchDir dir;
  const std::vector<std::string> args = {"sweep", kSweepData + "/small.json", "-o", dir.file("runs.csv"), "-q"};
  REQUIRE(runTrussmorph(args).status == 0);
  const auto whole = comparableRows(dir.file("runs.csv"));
  const std::string text = readWholeFile(dir.file("runs.csv"));
  // Rows 0..11; keep the header, rows 5 and 2 (out of order), and half of row 7 with no line end.
  std::vector<std::string> lines;
  for (std::size_t at = 0, next; at < text.size(); at = next + 1) {
    next = text.find('\n', at);
    lines.push_back(text.substr(at, next - at + 1));
  }
  std::filesystem::remove(dir.file("runs.csv"));
  std::ofstream(dir.file("runs.csv.partial")) << lines[0] << lines[6] << lines[3] << lines[8].substr(0, 30);
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  const CliRun resumed = runTrussmorph(resume);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK_THAT(resumed.out, Catch::Contains("12 runs (2 resumed)"));
  CHECK(comparableRows(dir.file("runs.csv")) == whole);
  // Resuming a finished sweep runs nothing and rewrites the same rows.
  const CliRun done = runTrussmorph(resume);
  CHECK_THAT(done.out, Catch::Contains("12 runs (12 resumed)"));
  CHECK(comparableRows(dir.file("runs.csv")) == whole);
}

TEST_CASE("resume refuses a changed spec with a message naming what changed, and leaves the files alone") {
  ScratchDir dir;
  json spec = {{"pairs", {"G2->G5"}}, {"robots", {1}}};
  const std::string path = writeSpec(dir, "s.json", spec);
  REQUIRE(runTrussmorph({"sweep", path, "-o", dir.file("runs.csv"), "-q"}).status == 0);
  const std::string before = readWholeFile(dir.file("runs.csv"));
  spec["robots"] = {1, 2};
  writeSpec(dir, "s.json", spec);
  const CliRun refused = runTrussmorph({"sweep", path, "-o", dir.file("runs.csv"), "--resume", "-q"});
  CHECK(refused.status == 65);
  CHECK_THAT(refused.err, Catch::Contains("cannot resume") && Catch::Contains("changed: robots") &&
                              Catch::Contains("--overwrite"));
  CHECK(readWholeFile(dir.file("runs.csv")) == before);
  // Without the meta file the rows' spec_id still tells.
  std::filesystem::remove(dir.file("runs.meta.json"));
  const CliRun rows = runTrussmorph({"sweep", path, "-o", dir.file("runs.csv"), "--resume", "-q"});
  CHECK(rows.status == 65);
  CHECK_THAT(rows.err, Catch::Contains("spec_id"));
}
