#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "sweep_test_support.hpp"

using namespace trussmorph::testing;
using nlohmann::json;

TEST_CASE("sweep -j 1 and -j 2 write identical rows, same spec, same bytes apart from wall times") {
  ScratchDir dir;
  const CliRun one = runTrussmorph({"sweep", kSmall, "-o", dir.file("a/runs.csv"), "-j", "1", "--quiet"});
  const CliRun two = runTrussmorph({"sweep", kSmall, "-o", dir.file("b/runs.csv"), "-j", "2", "--quiet"});
  INFO(one.err << two.err);
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  CHECK(one.err.empty());
  CHECK_THAT(one.out, Catch::Contains("12 runs: 12 ok"));
  const auto rows = comparableRows(dir.file("a/runs.csv"));
  REQUIRE(rows.size() == 13);
  CHECK(rows == comparableRows(dir.file("b/runs.csv")));
  CHECK(columnValues(rows, "run_id") == std::vector<std::string>{"0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11"});
  CHECK_FALSE(std::filesystem::exists(dir.file("a/runs.csv.partial")));
  const json meta = json::parse(readWholeFile(dir.file("a/runs.meta.json")));
  CHECK(meta["runs_total"] == 12);
  CHECK(meta["spec"]["base_seed"] == 7);
  CHECK(meta["finished"].is_string());
  CHECK(meta["spec_id"] == columnValues(rows, "spec_id").front());
}

TEST_CASE("every failure mode of a run is a row with a status, and the sweep carries on") {
  ScratchDir dir;
  const std::string spec = writeSpec(dir, "limits.json", {{"pairs", {"G1->G2"}}, {"robots", {1}}, {"max_events", 5}});
  const CliRun failures = runTrussmorph({"sweep", kSweepData + "/failures.json", "-o", dir.file("f.csv"), "-q"});
  const CliRun livelock = runTrussmorph({"sweep", spec, "-o", dir.file("l.csv"), "-q"});
  INFO(failures.err << livelock.err);
  REQUIRE(failures.status == 0);
  REQUIRE(livelock.status == 0);
  const auto rows = csvRows(dir.file("f.csv"));
  REQUIRE(rows.size() == 1 + 6);
  CHECK(columnValues(rows, "status") ==
        std::vector<std::string>{"ok", "input_error", "infeasible", "infeasible", "input_error", "input_error"});
  const auto reasons = columnValues(rows, "reason");
  CHECK_THAT(reasons[1], Catch::Contains("no-such-timing.ini"));
  CHECK_THAT(reasons[2], Catch::Contains("no valid order"));
  CHECK_THAT(reasons[4], Catch::Contains("no-such-structure.json"));
  CHECK(columnValues(rows, "makespan_s")[2].empty());
  CHECK(columnValues(rows, "source_bars")[2] == "1");
  CHECK(columnValues(rows, "grip_s")[1].empty());
  const auto limited = csvRows(dir.file("l.csv"));
  CHECK(columnValues(limited, "status") == std::vector<std::string>{"livelock"});
  CHECK(columnValues(limited, "makespan_s") == std::vector<std::string>{""});
  CHECK_FALSE(columnValues(limited, "events").front().empty());
}

TEST_CASE("a bad sweep spec or flag exits 64/65/66 with file, item and reason, and writes nothing") {
  ScratchDir dir;
  const std::string out = dir.file("out/runs.csv");
  std::ofstream(dir.file("syntax.json")) << "{\"pairs\": [\n";
  const CliRun syntax = runTrussmorph({"sweep", dir.file("syntax.json"), "-o", out});
  CHECK(syntax.status == 65);
  CHECK_THAT(syntax.err, Catch::Contains("syntax.json") && Catch::Contains("line"));
  const CliRun unknown = runTrussmorph({"sweep", writeSpec(dir, "u.json", {{"pairs", {"G1->G2"}}, {"robot", 2}}), "-o", out});
  CHECK(unknown.status == 65);
  CHECK_THAT(unknown.err, Catch::Contains("u.json: unknown key 'robot'"));
  const CliRun missing = runTrussmorph({"sweep", dir.file("absent.json"), "-o", out});
  CHECK(missing.status == 66);
  CHECK_THAT(missing.err, Catch::Contains("absent.json"));
  const CliRun flag = runTrussmorph({"sweep", kSmall, "--robots", "1,two", "-o", out});
  CHECK(flag.status == 64);
  CHECK_THAT(flag.err, Catch::Contains("--robots") && Catch::Contains("'two'"));
  const CliRun shard = runTrussmorph({"sweep", kSmall, "--shard", "3/3", "-o", out});
  CHECK(shard.status == 64);
  CHECK(runTrussmorph({"sweep", "-o", out}).status == 64);
  CHECK(runTrussmorph({"sweep", kSmall, "--frobnicate"}).status == 64);
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST_CASE("sweep --list prints the numbered runs without running them, flags override the file") {
  ScratchDir dir;
  const CliRun list = runTrussmorph({"sweep", kSmall, "--list", "--robots", "1,2,4", "-o", dir.file("runs.csv")});
  REQUIRE(list.status == 0);
  CHECK_THAT(list.out, Catch::StartsWith("run_id\tpair\ttiming\tpolicy\trobots\treplicate\tseed\n0\tG1->G3\tdefault\tsequential\t1\t0\t"));
  CHECK(std::count(list.out.begin(), list.out.end(), '\n') == 1 + 3 * 3 * 2);
  CHECK_FALSE(std::filesystem::exists(dir.file("runs.csv")));
  const CliRun flags = runTrussmorph({"sweep", "--pair", "all-builtin", "--policies", "sequential,window", "--list"});
  CHECK(std::count(flags.out.begin(), flags.out.end(), '\n') == 1 + 15 * 2);
}

TEST_CASE("existing output is refused without --resume or --overwrite, --overwrite replaces it") {
  ScratchDir dir;
  const std::vector<std::string> args = {"sweep", "--pair", "G2->G5", "-o", dir.file("runs.csv"), "-q"};
  REQUIRE(runTrussmorph(args).status == 0);
  const CliRun again = runTrussmorph(args);
  CHECK(again.status == 64);
  CHECK_THAT(again.err, Catch::Contains("--resume") && Catch::Contains("--overwrite"));
  std::vector<std::string> overwrite = args;
  overwrite.push_back("--overwrite");
  CHECK(runTrussmorph(overwrite).status == 0);
}

TEST_CASE("progress: a log line on a non-terminal stderr, nothing with --quiet, traces per run") {
  ScratchDir dir;
  const CliRun logged = runTrussmorph({"sweep", "--pair", "G2->G5", "--robots", "1,2", "-o", dir.file("a.csv"),
                                       "--traces", dir.file("traces")});
  REQUIRE(logged.status == 0);
  CHECK_THAT(logged.err, Catch::Contains("[sweep]") && Catch::Contains("2/2 runs, 0 failed"));
  CHECK(logged.err.find('\r') == std::string::npos);
  const CliRun quiet = runTrussmorph({"sweep", "--pair", "G2->G5", "-o", dir.file("b.csv"), "--quiet"});
  CHECK(quiet.err.empty());
  for (const char* name : {"run-000000.csv", "run-000001.csv"}) {
    const std::string trace = readWholeFile(dir.file(std::string("traces/") + name));
    CHECK_THAT(trace, Catch::StartsWith("robot,action,t_start_s,t_end_s"));
  }
}

TEST_CASE("a sweep with structural fills its columns with the totals of check --structural over the run's trace") {
  ScratchDir dir;
  const std::string spec = writeSpec(dir, "s.json", {{"pairs", {"G1->G6"}}, {"robots", {2}},
                                                     {"structural", {{"model", "frame"}, {"set", {{"robot_mass_kg", 3}}}}}});
  const CliRun sweep = runTrussmorph({"sweep", spec, "-o", dir.file("runs.csv"), "--traces", dir.file("traces"), "-q"});
  INFO(sweep.err);
  REQUIRE(sweep.status == 0);
  const auto rows = csvRows(dir.file("runs.csv"));
  REQUIRE(rows.size() == 2);
  CHECK(columnValues(rows, "structural_model") == std::vector<std::string>{"frame"});
  // The same run's trace through check --structural; the totals summed here from its steps.csv.
  REQUIRE(runTrussmorph({"plan", "G1", "G6", "-o", dir.file("plan.json")}).status == 0);
  const CliRun check = runTrussmorph({"check", dir.file("plan.json"), "--structural", "--set", "robot_mass_kg=3", "--trace",
                                      dir.file("traces/run-000000.csv"), "--steps", dir.file("steps.csv")});
  INFO(check.err);
  REQUIRE(check.status <= 1);
  const auto steps = csvRows(dir.file("steps.csv"));
  std::size_t mechanisms = 0;
  std::size_t over = 0;
  double largest = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (steps[i][4] == "1") {
      ++mechanisms;
      continue;
    }
    const double u = std::stod(steps[i][5]);
    over += u > 1;
    largest = std::max(largest, u);
  }
  CHECK(columnValues(rows, "structural_steps") == std::vector<std::string>{std::to_string(steps.size() - 1)});
  CHECK(columnValues(rows, "structural_mechanism_steps") == std::vector<std::string>{std::to_string(mechanisms)});
  CHECK(columnValues(rows, "structural_over_limit_steps") == std::vector<std::string>{std::to_string(over)});
  CHECK(std::stod(columnValues(rows, "structural_max_utilisation").front()) == Approx(largest).epsilon(1e-12));
  CHECK(largest > 0);
  // Without "structural" the columns stay empty; a bad structural item is a spec error.
  const std::string plain = writeSpec(dir, "p.json", {{"pairs", {"G1->G6"}}, {"robots", {2}}});
  REQUIRE(runTrussmorph({"sweep", plain, "-o", dir.file("plain.csv"), "-q"}).status == 0);
  const auto plainRows = csvRows(dir.file("plain.csv"));
  CHECK(columnValues(plainRows, "structural_model") == std::vector<std::string>{""});
  CHECK(columnValues(plainRows, "structural_max_utilisation") == std::vector<std::string>{""});
  const std::string bad = writeSpec(dir, "b.json", {{"pairs", {"G1->G6"}}, {"structural", {{"model", "beam"}}}});
  const CliRun refused = runTrussmorph({"sweep", bad, "-o", dir.file("bad.csv")});
  CHECK(refused.status == 65);
  CHECK_THAT(refused.err, Catch::Contains("b.json: structural.model") && Catch::Contains("frame or pin"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.csv")));
}
