#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "tests/experiments/run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::runTrussmorph;
using trussmorph::testing::ScratchDir;

namespace {

std::string data(const std::string& name) { return std::string(TRUSSMORPH_TEST_DATA) + "/agents/" + name; }

// stdout without the wall-time line, the one part that differs between runs.
std::string withoutWallTime(const std::string& out) {
  const auto at = out.find("wall time");
  return at == std::string::npos ? out : out.substr(0, at);
}

void expectFailure(const std::vector<std::string>& args, int status, const std::string& message) {
  const CliRun run = runTrussmorph(args);
  INFO(run.err);
  CHECK(run.status == status);
  CHECK_THAT(run.err, Catch::Contains(message));
}

}  // namespace

TEST_CASE("simulate writes a trace that check-trace accepts and the same inputs give the same bytes", "[cli][agents]") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G2", "-o", dir.file("plan.json")}).status == 0);
  const CliRun a = runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "4", "--policy", "window", "--seed",
                                  "3", "--check", "--trace", dir.file("a.csv")});
  INFO(a.err);
  REQUIRE(a.status == 0);
  CHECK_THAT(a.out, Catch::Contains("status      completed"));
  CHECK_THAT(a.out, Catch::Contains("makespan"));
  const CliRun b = runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "4", "--policy", "window", "--seed",
                                  "3", "--check", "--trace", dir.file("b.csv")});
  CHECK(readWholeFile(dir.file("a.csv")) == readWholeFile(dir.file("b.csv")));
  CHECK(withoutWallTime(a.out) == withoutWallTime(b.out));
  const CliRun check = runTrussmorph({"check-trace", dir.file("a.csv"), dir.file("plan.json")});
  CHECK(check.status == 0);
  CHECK_THAT(check.out, Catch::Contains(": ok ("));
}

TEST_CASE("check-trace checks durations against the timing the trace was simulated with", "[cli][agents]") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G2", "G3", "-o", dir.file("plan.json")}).status == 0);
  REQUIRE(runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "3", "--set", "detach_s=7", "--trace",
                         dir.file("t.csv")})
              .status == 0);
  const CliRun plain = runTrussmorph({"check-trace", dir.file("t.csv"), dir.file("plan.json")});
  CHECK(plain.status == 1);
  CHECK_THAT(plain.out, Catch::Contains("lasts 7 s, the timing model gives 10 s for detach_s"));
  const CliRun same = runTrussmorph({"check-trace", dir.file("t.csv"), dir.file("plan.json"), "--set", "detach_s=7"});
  INFO(same.out << same.err);
  CHECK(same.status == 0);
  expectFailure({"check-trace", dir.file("t.csv"), dir.file("plan.json"), "--set", "detach_s=-1"}, 65, "detach_s");
}

TEST_CASE("simulate SOURCE TARGET --json prints one JSON object", "[cli][agents]") {
  const CliRun run = runTrussmorph({"simulate", "G2", "G3", "--robots", "2", "--policy", "window", "--json"});
  INFO(run.err);
  REQUIRE(run.status == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["status"] == "completed");
  CHECK(doc["robots"] == 2);
  CHECK(doc["makespan_s"].get<double>() > 0);
  CHECK(doc["actions"]["detach"]["count"].get<int>() > 0);
  CHECK(doc.contains("wall_time_s"));
}

TEST_CASE("print-timing prints the effective values, which read back", "[cli][agents]") {
  ScratchDir dir;
  const CliRun printed = runTrussmorph({"simulate", "--timing", data("good.ini"), "--set", "detach_s=7", "--print-timing"});
  REQUIRE(printed.status == 0);
  CHECK_THAT(printed.out, Catch::Contains("grip_s = 3"));
  CHECK_THAT(printed.out, Catch::Contains("detach_s = 7"));
  CHECK_THAT(printed.out, Catch::Contains("capacity = 2"));
  std::ofstream(dir.file("t.ini")) << printed.out;
  const CliRun again = runTrussmorph({"simulate", "--timing", dir.file("t.ini"), "--print-timing"});
  CHECK(again.out == printed.out);
}

TEST_CASE("check-trace reports a broken trace with status 1", "[cli][agents]") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G4", "G5", "-o", dir.file("plan.json")}).status == 0);
  REQUIRE(runTrussmorph({"simulate", dir.file("plan.json"), "--robots", "2", "--trace", dir.file("t.csv")}).status == 0);
  std::string text = readWholeFile(dir.file("t.csv"));
  const auto detach = text.find(",detach,");
  REQUIRE(detach != std::string::npos);
  const auto lineStart = text.rfind('\n', detach) + 1;
  text.erase(lineStart, text.find('\n', detach) + 1 - lineStart);
  std::ofstream(dir.file("broken.csv")) << text;
  const CliRun run = runTrussmorph({"check-trace", dir.file("broken.csv"), dir.file("plan.json")});
  CHECK(run.status == 1);
  CHECK_THAT(run.out, Catch::Contains("violation: line"));
}

TEST_CASE("bad timing input: message and exit status 65", "[cli][agents][errors]") {
  expectFailure({"simulate", "G2", "G3", "--timing", data("unknown_key.ini")}, 65, "unknown timing key 'grip_speed'");
  expectFailure({"simulate", "G2", "G3", "--timing", data("negative_rate.ini")}, 65, "hinge_rate_deg_s");
  expectFailure({"simulate", "G2", "G3", "--timing", data("zero_capacity.ini")}, 65, "capacity");
  expectFailure({"simulate", "G2", "G3", "--timing", data("not_a_number.ini")}, 65, "not a number");
  expectFailure({"simulate", "G2", "G3", "--set", "grip_s=-1"}, 65, "--set: grip_s");
  expectFailure({"simulate", "G2", "G3", "--set", "warp=9"}, 65, "unknown timing key 'warp'");
  expectFailure({"simulate", "G2", "G3", "--set", "grip_s"}, 64, "expected KEY=VALUE");
  expectFailure({"simulate", "G2", "G3", "--timing", data("absent.ini")}, 66, "cannot open");
}

TEST_CASE("bad robots and start positions: message and exit status", "[cli][agents][errors]") {
  expectFailure({"simulate", "G2", "G3", "--robots=0"}, 64, "--robots must be at least 1, got 0");
  expectFailure({"simulate", "G2", "G3", "--robots=-3"}, 64, "--robots must be at least 1, got -3");
  expectFailure({"simulate", "G2", "G3", "--robots", "many"}, 64, "--robots: expected an integer");
  expectFailure({"simulate", "G2", "G3", "--policy", "chaos"}, 64, "--policy: expected critical-path, sequential or window");
  expectFailure({"simulate", "G2", "G3", "--starts", data("starts_missing_bar.txt")}, 65, "is not in the source structure");
  expectFailure({"simulate", "G2", "G3", "--starts", data("starts_not_ground.txt")}, 65, "does not touch the ground");
  expectFailure({"simulate", "G2", "G3", "--robots", "2", "--starts", data("starts_twice.txt")}, 65,
                "already taken by robot 0");
  expectFailure({"simulate", "G2", "G3", "--robots", "3", "--starts", data("starts_ok.txt")}, 65,
                "names 2 start(s) for 3 robot(s)");
  const CliRun ok = runTrussmorph({"simulate", "G2", "G3", "--robots", "2", "--starts", data("starts_ok.txt"), "--check"});
  INFO(ok.err);
  CHECK(ok.status == 0);
}

TEST_CASE("malformed trace CSV for check-trace: message and exit status 65", "[cli][agents][errors]") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G2", "G3", "-o", dir.file("plan.json")}).status == 0);
  expectFailure({"check-trace", data("trace_bad_header.csv"), dir.file("plan.json")}, 65, "expected the header");
  expectFailure({"check-trace", data("trace_bad_action.csv"), dir.file("plan.json")}, 65, ":3: unknown action 'jump'");
  expectFailure({"check-trace", data("trace_bad_times.csv"), dir.file("plan.json")}, 65, ":3: t_end_s is before t_start_s");
  expectFailure({"check-trace", data("absent.csv"), dir.file("plan.json")}, 66, "cannot open");
  expectFailure({"check-trace", data("trace_bad_header.csv")}, 64, "missing plan");
}
