// Regression tests for issue #15: each hostile input found there, run through the CLI as a user
// would, gets a clear message and the right exit status (docs/formats.md), never a crash.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::runTrussmorph;
using trussmorph::testing::ScratchDir;
using trussmorph::testing::shellQuote;
using trussmorph::testing::writeWholeFile;

namespace {

const std::string kHostile = std::string(TRUSSMORPH_TEST_DATA) + "/hostile/";

// `trussmorph args...` with stdout into /dev/full; the exit status.
int statusWithFullStdout(const std::vector<std::string>& args) {
  std::string command = shellQuote(TRUSSMORPH_CLI);
  for (const std::string& a : args) command.append(" ").append(shellQuote(a));
  command.append(" </dev/null >/dev/full 2>/dev/null");
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

// A plan of G1 -> G3 and its trace, written into `dir`.
void planAndTrace(const ScratchDir& dir) {
  REQUIRE(runTrussmorph({"plan", "G1", "G3", "-o", dir.file("plan.json")}).status == 0);
  REQUIRE(runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "2", "--trace", dir.file("trace.csv")}).status == 0);
}

}  // namespace

TEST_CASE("#1 coordinates near 2^30 are refused with 65 by plan, simulate and sweep, which still finishes") {
  for (const char* file : {"coordinate-near-2p30.json", "coordinate-minus-2p30.json"}) {
    INFO(file);
    const CliRun asTarget = runTrussmorph({"plan", "G1", kHostile + file, "-o", "/dev/null"});
    CHECK(asTarget.status == 65);
    CHECK_THAT(asTarget.err, Catch::Contains(file) && Catch::Contains("out of range"));
    CHECK(runTrussmorph({"plan", kHostile + file, "G1", "-o", "/dev/null"}).status == 65);
    CHECK(runTrussmorph({"simulate", kHostile + file, "G1"}).status == 65);
    ScratchDir dir;
    const CliRun sweep = runTrussmorph({"sweep", "--pair", kHostile + file + "->G1", "-o", dir.file("runs.csv"), "-q"});
    CHECK(sweep.status == 0);
    CHECK_THAT(sweep.out, Catch::Contains("1 input_error"));
  }
}

TEST_CASE("#1 structures at the edge of the coordinate range plan, check and simulate both ways") {
  ScratchDir dir;
  const std::string edge = kHostile + "coordinate-edge.json";
  for (const auto& [source, target] : {std::pair{edge, std::string("G1")}, std::pair{std::string("G1"), edge}}) {
    REQUIRE(runTrussmorph({"plan", source, target, "-o", dir.file("plan.json")}).status == 0);
    CHECK(runTrussmorph({"check", dir.file("plan.json")}).status == 0);
    const CliRun sim = runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "3", "--trace", dir.file("t.csv")});
    CHECK(sim.status == 0);
    CHECK(runTrussmorph({"check-trace", dir.file("t.csv"), dir.file("plan.json")}).status == 0);
  }
}

TEST_CASE("#2 JSON nested 65,500 levels deep is refused with 65 in every JSON input") {
  ScratchDir dir;
  const std::string deep = dir.file("deep.json");
  writeWholeFile(deep, std::string(65500, '[') + std::string(65500, ']'));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plan", deep, "G1", "-o", "/dev/null"}, {"check", deep}, {"sweep", deep, "--list"},
        {"simulate", deep}, {"merge", dir.file("runs.csv"), "-o", dir.file("merged.csv")}}) {
    if (args[0] == "merge") {
      writeWholeFile(dir.file("runs.csv"), "");
      writeWholeFile(dir.file("runs.meta.json"), std::string(65500, '[') + std::string(65500, ']'));
    }
    INFO(args[0]);
    const CliRun run = runTrussmorph(args);
    CHECK(run.status == 65);
    CHECK_THAT(run.err, Catch::Contains("nested deeper than 64"));
  }
  const CliRun sweep = runTrussmorph({"sweep", "--pair", deep + "->G1", "-o", dir.file("s.csv"), "-q"});
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.out, Catch::Contains("1 input_error"));
}

TEST_CASE("#3 check-trace refuses robot ids 2^64-1, 2^32 and 10^10 against the trace's own rows") {
  ScratchDir dir;
  planAndTrace(dir);
  const std::string trace = readWholeFile(dir.file("trace.csv"));
  const std::size_t row = trace.find('\n', trace.find('\n') + 1) + 1;  // the second data row
  for (const std::string id : {"18446744073709551615", "4294967296", "10000000000"}) {
    INFO(id);
    writeWholeFile(dir.file("bad.csv"), trace.substr(0, row) + id + trace.substr(trace.find(',', row)));
    const CliRun run = runTrussmorph({"check-trace", dir.file("bad.csv"), dir.file("plan.json")});
    CHECK(run.status == 1);
    CHECK_THAT(run.out, Catch::Contains("robot id " + id));
  }
}

TEST_CASE("#4 integers out of range are refused, never wrapped, in structure, plan, trace, start and meta files") {
  const CliRun coordinate = runTrussmorph({"plan", kHostile + "coordinate-2p64-minus-1.json", "G1", "-o", "/dev/null"});
  CHECK(coordinate.status == 65);
  CHECK_THAT(coordinate.err, Catch::Contains("18446744073709551615 is out of range"));
  ScratchDir dir;
  planAndTrace(dir);
  const auto plan = nlohmann::json::parse(readWholeFile(dir.file("plan.json")));
  auto rotated = plan;
  rotated["placement"]["rotation_deg"] = 4294967386ULL;  // 2^32 + 90
  writeWholeFile(dir.file("rotated.json"), rotated.dump());
  const CliRun rotation = runTrussmorph({"check", dir.file("rotated.json")});
  CHECK(rotation.status == 65);
  CHECK_THAT(rotation.err, Catch::Contains("rotation_deg") && Catch::Contains("out of range"));
  auto costly = plan;
  costly["summary"]["matching_cost"] = 18446744073709551615ULL;
  writeWholeFile(dir.file("costly.json"), costly.dump());
  const CliRun cost = runTrussmorph({"check", dir.file("costly.json")});
  CHECK(cost.status == 65);
  CHECK_THAT(cost.err, Catch::Contains("matching_cost") && Catch::Contains("out of range"));
  writeWholeFile(dir.file("starts.txt"), "(4294967296,0,0)-(4294967297,0,0)\n");
  const CliRun starts = runTrussmorph({"simulate", dir.file("plan.json"), "--starts", dir.file("starts.txt")});
  CHECK(starts.status == 65);
  const std::string trace = readWholeFile(dir.file("trace.csv"));
  writeWholeFile(dir.file("far.csv"), std::string(trace.substr(0, trace.find('\n') + 1)) + "0,start,0,0,,4294967296,0,0,,,\n");
  const CliRun far = runTrussmorph({"check-trace", dir.file("far.csv"), dir.file("plan.json")});
  CHECK(far.status == 65);
  CHECK_THAT(far.err, Catch::Contains("far.csv:2"));
}

TEST_CASE("#5 bytes after a NUL are not ignored in structure and plan files") {
  const CliRun structure = runTrussmorph({"plan", kHostile + "nul-then-garbage.json", "G1", "-o", "/dev/null"});
  CHECK(structure.status == 65);
  CHECK_THAT(structure.err, Catch::Contains("NUL byte"));
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G2", "-o", dir.file("plan.json")}).status == 0);
  writeWholeFile(dir.file("nul.json"), readWholeFile(dir.file("plan.json")) + std::string(1, '\0') + " garbage {{{");
  const CliRun plan = runTrussmorph({"check", dir.file("nul.json")});
  CHECK(plan.status == 65);
  CHECK_THAT(plan.err, Catch::Contains("NUL byte"));
}

TEST_CASE("#6 a failed write to stdout exits 73 for generate, check, plan, simulate --json, sweep --list and --help") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G2", "-o", dir.file("plan.json")}).status == 0);
  CHECK(statusWithFullStdout({"generate", "box", "3x3x3"}) == 73);
  CHECK(statusWithFullStdout({"check", dir.file("plan.json")}) == 73);
  CHECK(statusWithFullStdout({"plan", "G1", "G2", "-o", dir.file("again.json")}) == 73);
  CHECK(statusWithFullStdout({"simulate", dir.file("plan.json"), "--json"}) == 73);
  CHECK(statusWithFullStdout({"sweep", "--pair", "G1->G2", "--list"}) == 73);
  CHECK(statusWithFullStdout({"--help"}) == 73);
}

TEST_CASE("#7 -o onto a FIFO writes through it and onto a symlink replaces its target, not the link") {
  ScratchDir dir;
  REQUIRE(::mkfifo(dir.file("fifo").c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] { received = readWholeFile(dir.file("fifo")); });
  const CliRun fifo = runTrussmorph({"generate", "tower", "2", "-o", dir.file("fifo")});
  reader.join();
  CHECK(fifo.status == 0);
  CHECK_THAT(received, Catch::Contains("\"bars\""));
  CHECK(std::filesystem::is_fifo(dir.file("fifo")));
  writeWholeFile(dir.file("real.json"), "old");
  std::filesystem::create_symlink("real.json", dir.file("link.json"));
  REQUIRE(runTrussmorph({"generate", "tower", "2", "-o", dir.file("link.json")}).status == 0);
  CHECK(std::filesystem::is_symlink(dir.file("link.json")));
  CHECK_THAT(readWholeFile(dir.file("real.json")), Catch::Contains("\"bars\""));
}

TEST_CASE("#8 timing values that would overflow later are refused with 65 naming the file and the key") {
  for (const auto& [file, key] : {std::pair{"timing-tiny-hinge-rate.ini", "hinge_rate_deg_s"},
                                  std::pair{"timing-tiny-translate-speed.ini", "translate_speed_m_s"},
                                  std::pair{"timing-huge-grip.ini", "grip_s"}}) {
    INFO(file);
    const CliRun run = runTrussmorph({"simulate", "G1", "G3", "--timing", kHostile + file});
    CHECK(run.status == 65);
    CHECK_THAT(run.err, Catch::Contains(file) && Catch::Contains(key) && Catch::Contains("out of range"));
  }
}

TEST_CASE("#9 inputs that ask for unbounded work are refused at once: runs_total, a random count, --robots") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"sweep", "--pair", "G1->G2", "-o", dir.file("runs.csv"), "-q"}).status == 0);
  auto meta = nlohmann::json::parse(readWholeFile(dir.file("runs.meta.json")));
  meta["runs_total"] = 1000000000000000ULL;
  writeWholeFile(dir.file("runs.meta.json"), meta.dump());
  const CliRun merge = runTrussmorph({"merge", dir.file("runs.csv"), "-o", dir.file("merged.csv")});
  CHECK(merge.status == 65);
  CHECK_THAT(merge.err, Catch::Contains("runs_total"));
  const CliRun random = runTrussmorph({"sweep", "--pair", "random:cubes=2,count=18446744073709551615,seed=1", "--list"});
  CHECK(random.status == 65);
  CHECK_THAT(random.err, Catch::Contains("count must be between 1 and 1000000"));
  const CliRun robots = runTrussmorph({"simulate", "G1", "G2", "--robots", "100000000"});
  CHECK(robots.status == 64);
  CHECK_THAT(robots.err, Catch::Contains("--robots must be at most 10000"));
}

TEST_CASE("#10 a sweep resumes and merges whether its spec's paths are spelled relative or absolute") {
  ScratchDir dir;
  std::filesystem::copy_file(kHostile + "coordinate-edge.json", dir.file("edge.json"));
  writeWholeFile(dir.file("spec.json"), R"({"pairs": ["edge.json->G1"], "robots": [1, 2]})");
  const std::string relative = "cd " + shellQuote(dir.path().string()) + " && " + shellQuote(TRUSSMORPH_CLI) +
                               " sweep spec.json --shard 0/2 -o part.csv -q >/dev/null 2>&1";
  REQUIRE(std::system(relative.c_str()) == 0);
  const CliRun absolute = runTrussmorph({"sweep", dir.file("spec.json"), "--shard", "1/2", "-o", dir.file("part.csv"), "-q"});
  REQUIRE(absolute.status == 0);
  const CliRun resumed = runTrussmorph({"sweep", dir.file("spec.json"), "--shard", "0/2", "-o", dir.file("part.csv"), "--resume", "-q"});
  CHECK(resumed.status == 0);
  const CliRun merged = runTrussmorph({"merge", dir.file("part.shard-0-of-2.csv"), dir.file("part.shard-1-of-2.csv"), "-o", dir.file("all.csv")});
  CHECK(merged.status == 0);
  INFO(merged.err);
}

TEST_CASE("#11 messages cap echoed values and escape control bytes") {
  ScratchDir dir;
  writeWholeFile(dir.file("long.json"), "{\"name\": 7, \"cubes\": [[0,0,0]], \"bars\": [[\"" + std::string(1 << 20, 'x') + "\"]]}");
  const CliRun longValue = runTrussmorph({"plan", dir.file("long.json"), "G1", "-o", "/dev/null"});
  CHECK(longValue.status == 65);
  CHECK(longValue.err.size() < 400);
  planAndTrace(dir);
  const std::string trace = readWholeFile(dir.file("trace.csv"));
  writeWholeFile(dir.file("ctl.csv"), trace.substr(0, trace.find('\n') + 1) + "0,\x1b[31mred" + std::string(1 << 20, 'y') + ",0,0,,,,,,,\n");
  const CliRun control = runTrussmorph({"check-trace", dir.file("ctl.csv"), dir.file("plan.json")});
  CHECK(control.status == 65);
  CHECK_THAT(control.err, Catch::Contains("\\x1B[31mred"));
  CHECK(control.err.find('\x1b') == std::string::npos);
  CHECK(control.err.size() < 400);
}

TEST_CASE("#11 simulate names a plan file that does not check, and check-trace checks the plan first") {
  ScratchDir dir;
  planAndTrace(dir);
  auto plan = nlohmann::json::parse(readWholeFile(dir.file("plan.json")));
  plan["summary"]["cost"] = plan["summary"]["cost"].get<long>() + 1;
  writeWholeFile(dir.file("bad-plan.json"), plan.dump());
  REQUIRE(runTrussmorph({"check", dir.file("bad-plan.json")}).status == 1);
  const CliRun simulate = runTrussmorph({"simulate", dir.file("bad-plan.json")});
  CHECK(simulate.status == 65);
  CHECK_THAT(simulate.err, Catch::Contains("bad-plan.json: the plan does not check"));
  const CliRun checkTrace = runTrussmorph({"check-trace", dir.file("trace.csv"), dir.file("bad-plan.json")});
  CHECK(checkTrace.status == 65);
  CHECK_THAT(checkTrace.err, Catch::Contains("bad-plan.json: the plan does not check"));
}

TEST_CASE("#11 a plan whose top level is an array says it expected an object, and demo -j 0 is refused") {
  const CliRun array = runTrussmorph({"check", kHostile + "plan-top-level-array.json"});
  CHECK(array.status == 65);
  CHECK_THAT(array.err, Catch::Contains("expected an object"));
  CHECK_THAT(array.err, !Catch::Contains("unknown key"));
  const CliRun demo = runTrussmorph({"demo", "-j", "0", "--out", "/nonexistent/never"});
  CHECK(demo.status == 64);
  CHECK_THAT(demo.err, Catch::Contains("--jobs must be at least 1"));
}

TEST_CASE("a timing file line that holds Boost's placeholder %invalid_line% is refused with 65 at once, not a hang (found by timing_ini_fuzz)") {
  const CliRun run = runTrussmorph({"simulate", "G1", "G3", "--timing", kHostile + "timing-placeholder-line.ini"});
  CHECK(run.status == 65);
  CHECK_THAT(run.err, Catch::Contains("timing-placeholder-line.ini: expected 'key = value'") &&
                          Catch::Contains("got '%invalid_line%'"));
}

TEST_CASE("a mechanics file line that holds Boost's placeholder %invalid_line% is refused with 65 at once, not a hang") {
  const CliRun run = runTrussmorph({"analyse", "G1", "--mechanics", kHostile + "mechanics-placeholder-line.ini"});
  CHECK(run.status == 65);
  CHECK_THAT(run.err, Catch::Contains("mechanics-placeholder-line.ini: expected 'key = value'") &&
                          Catch::Contains("got '%invalid_line%'"));
}

TEST_CASE("a sweep pair whose file path holds a NUL byte is refused with 65, not resolved to another file (found by structure_ref_fuzz)") {
  ScratchDir dir;
  const CliRun run = runTrussmorph({"sweep", "--spec", kHostile + "sweep-pair-path-with-nul.json", "-o", dir.file("runs.csv"), "-q"});
  CHECK(run.status == 65);
  CHECK_THAT(run.err, Catch::Contains("sweep-pair-path-with-nul.json") && Catch::Contains("holds a NUL byte") &&
                          Catch::Contains("\\x00"));
  CHECK_FALSE(std::filesystem::exists(dir.file("runs.csv")));
}

TEST_CASE("a random family whose last seed would pass 2^64-1 is refused with 65, not wrapped to seed 0") {
  const CliRun wraps = runTrussmorph({"sweep", "--pair", "random:cubes=6,count=2,seed=18446744073709551613", "--list"});
  CHECK(wraps.status == 65);
  CHECK_THAT(wraps.err, Catch::Contains("seed + 2 * count - 1, is above 18446744073709551615"));
  const CliRun fits = runTrussmorph({"sweep", "--pair", "random:cubes=6,count=2,seed=18446744073709551612", "--list"});
  CHECK(fits.status == 0);
  CHECK_THAT(fits.out, Catch::Contains("seed=18446744073709551615") && !Catch::Contains("seed=0"));
}

TEST_CASE("an endless device as a structure, timing or sweep file is refused with 65 at that format's size limit") {
  const CliRun structure = runTrussmorph({"plan", "/dev/zero", "G1", "-o", "/dev/null"});
  CHECK(structure.status == 65);
  CHECK_THAT(structure.err, Catch::Contains("/dev/zero: larger than 64 MiB"));
  const CliRun timing = runTrussmorph({"simulate", "G1", "G3", "--timing", "/dev/zero"});
  CHECK(timing.status == 65);
  CHECK_THAT(timing.err, Catch::Contains("/dev/zero: larger than 1 MiB"));
  ScratchDir dir;
  const CliRun sweep = runTrussmorph({"sweep", "--spec", "/dev/zero", "-o", dir.file("runs.csv"), "-q"});
  CHECK(sweep.status == 65);
  CHECK_THAT(sweep.err, Catch::Contains("/dev/zero: larger than 16 MiB"));
  CHECK_FALSE(std::filesystem::exists(dir.file("runs.csv")));
}
