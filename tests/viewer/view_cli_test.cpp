#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "tests/experiments/run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::runTrussmorph;
using trussmorph::testing::ScratchDir;

namespace {

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::set<std::string> filesIn(const ScratchDir& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) names.insert(entry.path().filename().string());
  return names;
}

// A plan of G1 -> G3 and a trace of it with K robots, in `dir`.
void planAndTrace(const ScratchDir& dir, const std::string& target, int robots) {
  REQUIRE(runTrussmorph({"plan", "G1", target, "-o", dir.file("plan-" + target + ".json")}).status == 0);
  REQUIRE(runTrussmorph({"simulate", dir.file("plan-" + target + ".json"), "--robots", std::to_string(robots), "--policy",
                         "window", "--trace", dir.file("trace-" + target + ".csv")})
              .status == 0);
}

// `view` fails with `status`, says `message`, and leaves the directory as it was.
void expectRefusal(const ScratchDir& dir, const std::vector<std::string>& args, int status, const std::string& message) {
  const std::set<std::string> before = filesIn(dir);
  const CliRun run = runTrussmorph(args);
  INFO(run.err);
  CHECK(run.status == status);
  CHECK_THAT(run.err, Catch::Contains(message));
  CHECK(run.out.empty());
  CHECK(filesIn(dir) == before);
}

}  // namespace

TEST_CASE("view writes one page holding three.js, its licence and the data, with no external reference, and prints its path") {
  ScratchDir dir;
  planAndTrace(dir, "G3", 2);
  const std::string page = dir.file("replay.html");
  const CliRun run = runTrussmorph({"view", dir.file("plan-G3.json"), "--trace", dir.file("trace-G3.csv"), "-o", page});
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out == page + "\n");
  const std::string html = readWholeFile(page);
  CHECK_THAT(html, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK_THAT(html, Catch::Contains("REVISION=\"111\""));                 // three.js r111 itself
  CHECK_THAT(html, Catch::Contains("Copyright (c) 2010-2019 three.js authors"));
  CHECK_THAT(html, Catch::Contains("\"format\":\"trussmorph.replay\""));
  CHECK_THAT(html, Catch::Contains("<title>G1 -&gt; G3 - trussmorph replay</title>"));
  CHECK_THAT(html, !Catch::Contains("<script src"));
  CHECK_THAT(html, !Catch::Contains("<link"));
  CHECK_THAT(html, !Catch::Contains("@DATA@"));
  // The same inputs give the same bytes.
  REQUIRE(runTrussmorph({"view", dir.file("plan-G3.json"), "--trace", dir.file("trace-G3.csv"), "-o", dir.file("again.html")}).status == 0);
  CHECK(readWholeFile(dir.file("again.html")) == html);
}

TEST_CASE("view escapes a title so that it cannot end the page's data or title elements") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G2", "-o", dir.file("plan.json")}).status == 0);
  const CliRun run = runTrussmorph({"view", dir.file("plan.json"), "-o", dir.file("p.html"), "--title", "</script><b>&"});
  REQUIRE(run.status == 0);
  const std::string html = readWholeFile(dir.file("p.html"));
  CHECK_THAT(html, Catch::Contains("<title>&lt;/script&gt;&lt;b&gt;&amp; - trussmorph replay</title>"));
  CHECK_THAT(html, Catch::Contains("\"title\":\"\\u003c/script>\\u003cb>&\""));
  CHECK_THAT(html, !Catch::Contains("</script><b>"));
}

TEST_CASE("view refuses a malformed plan file with status 65 and writes nothing") {
  ScratchDir dir;
  writeFile(dir.file("bad.json"), "{\"format\": \"trussmorph.plan\", \"version\": 2, \"moves\": [");
  expectRefusal(dir, {"view", dir.file("bad.json"), "-o", dir.file("r.html")}, 65, "bad.json");
}

TEST_CASE("view refuses a plan whose moves do not check with status 65 and writes nothing") {
  ScratchDir dir;
  REQUIRE(runTrussmorph({"plan", "G1", "G3", "-o", dir.file("plan.json")}).status == 0);
  const std::string text = readWholeFile(dir.file("plan.json"));
  // The first move's element becomes another one: the plan moves an element from where it is not.
  const auto at = text.find("\"element\": ");
  REQUIRE(at != std::string::npos);
  const auto digits = text.find_first_of(",\n}", at + 11);
  const std::string element = text.substr(at + 11, digits - at - 11);
  writeFile(dir.file("plan.json"), text.substr(0, at + 11) + (element == "0" ? "1" : "0") + text.substr(digits));
  expectRefusal(dir, {"view", dir.file("plan.json"), "-o", dir.file("r.html")}, 65, "not a valid plan");
}

TEST_CASE("view refuses a trace of another plan with status 65 and leaves an existing page untouched") {
  ScratchDir dir;
  planAndTrace(dir, "G3", 2);
  planAndTrace(dir, "G2", 2);
  writeFile(dir.file("r.html"), "the page from before");
  expectRefusal(dir, {"view", dir.file("plan-G3.json"), "--trace", dir.file("trace-G2.csv"), "-o", dir.file("r.html")}, 65,
                "does not execute the plan");
  CHECK(readWholeFile(dir.file("r.html")) == "the page from before");
}

TEST_CASE("view refuses a trace cut short, or malformed, with status 65 naming the trace") {
  ScratchDir dir;
  planAndTrace(dir, "G3", 2);
  const std::string trace = readWholeFile(dir.file("trace-G3.csv"));
  const auto attach = trace.rfind(",attach,");  // the last attach dropped: one move is never finished
  REQUIRE(attach != std::string::npos);
  const auto lineStart = trace.rfind('\n', attach) + 1;
  writeFile(dir.file("short.csv"), trace.substr(0, lineStart) + trace.substr(trace.find('\n', attach) + 1));
  expectRefusal(dir, {"view", dir.file("plan-G3.json"), "--trace", dir.file("short.csv"), "-o", dir.file("r.html")}, 65,
                "short.csv: does not execute the plan");
  writeFile(dir.file("garbled.csv"), trace.substr(0, trace.rfind('\n', trace.size() / 2) + 1) + "0,fly,1,2,,0,0,0,1,0,0\n");
  expectRefusal(dir, {"view", dir.file("plan-G3.json"), "--trace", dir.file("garbled.csv"), "-o", dir.file("r.html")}, 65,
                "unknown action 'fly'");
}

TEST_CASE("view refuses a trace naming a robot beyond the viewer's limit before replaying it") {
  ScratchDir dir;
  planAndTrace(dir, "G3", 1);
  writeFile(dir.file("many.csv"), readWholeFile(dir.file("trace-G3.csv")) + "4000000000,start,0,0,,,,,,,\n");
  expectRefusal(dir, {"view", dir.file("plan-G3.json"), "--trace", dir.file("many.csv"), "-o", dir.file("r.html")}, 65,
                "robot 4000000000: the viewer shows robots 0 to 1023");
}

TEST_CASE("view reports a missing input with status 66 and a missing -o with status 64") {
  ScratchDir dir;
  expectRefusal(dir, {"view", dir.file("absent.json"), "-o", dir.file("r.html")}, 66, "absent.json");
  REQUIRE(runTrussmorph({"plan", "G1", "G2", "-o", dir.file("plan.json")}).status == 0);
  expectRefusal(dir, {"view", dir.file("plan.json")}, 64, "missing -o");
}
