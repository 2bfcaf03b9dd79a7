#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>

#include "sweep_test_support.hpp"

using namespace trussmorph::testing;

namespace {

const std::string kPlotScript = std::string(TRUSSMORPH_TEST_DATA) + "/../../experiments/plot.py";

std::uint32_t bigEndian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(bytes.at(at + i));
  return value;
}

// A PNG signature, an IHDR chunk first, and its width and height at least the given size.
void checkPng(const std::string& path, std::uint32_t minWidth, std::uint32_t minHeight) {
  INFO(path);
  const std::string png = readWholeFile(path);
  REQUIRE(png.size() > 10000);
  REQUIRE(png.substr(0, 8) == "\x89PNG\r\n\x1a\n");
  REQUIRE(png.substr(12, 4) == "IHDR");
  CHECK(bigEndian(png, 16) >= minWidth);
  CHECK(bigEndian(png, 20) >= minHeight);
}

void checkSvg(const std::string& path) {
  INFO(path);
  const std::string svg = readWholeFile(path);
  CHECK(svg.size() > 10000);
  CHECK_THAT(svg, Catch::Contains("<svg") && Catch::Contains("</svg>"));
}

}  // namespace

TEST_CASE("plot.py draws makespan, speedup and a Gantt chart as non-trivial PNG and SVG files") {
  ScratchDir dir;
  const CliRun sweep = runTrussmorph({"sweep", "--pair", "G2->G5", "--pair", "G1->G3", "--robots", "1,2",
                                      "--replicates", "2", "-o", dir.file("runs.csv"), "--traces", dir.file("traces"), "-q"});
  REQUIRE(sweep.status == 0);
  const std::string command = "/usr/bin/python3 " + shellQuote(kPlotScript) + " " + shellQuote(dir.file("runs.csv")) +
                              " --trace " + shellQuote(dir.file("traces/run-000003.csv")) + " --out " +
                              shellQuote(dir.file("plots")) + " > " + shellQuote(dir.file("plot.log")) + " 2>&1";
  const int status = std::system(command.c_str());
  INFO(readWholeFile(dir.file("plot.log")));
  REQUIRE(status == 0);
  checkPng(dir.file("plots/makespan_vs_robots.png"), 400, 300);
  checkPng(dir.file("plots/speedup.png"), 400, 300);
  checkPng(dir.file("plots/gantt.png"), 600, 150);
  for (const char* name : {"makespan_vs_robots.svg", "speedup.svg", "gantt.svg"}) checkSvg(dir.file(std::string("plots/") + name));
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("plots"))) {
    CHECK(entry.path().filename().string().front() != '.');  // no temporary file left behind
  }
}
