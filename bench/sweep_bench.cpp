#include "bench/sweep_bench.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/child.hpp"
#include "bench/spread.hpp"

namespace trussmorph::bench {

namespace {

std::vector<std::string> sweepCommand(const BenchConfig& config, unsigned jobs, const std::string& csv) {
  return {config.trussmorph, "sweep",  "--pair",  "all-builtin", "--policies", "sequential,window",
          "--robots",        "1,2,4,8", "-j",      std::to_string(jobs),        "-o", csv,
          "--overwrite",     "--quiet"};
}

std::size_t dataLines(const std::string& path) {
  std::ifstream in(path);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) lines += line.empty() ? 0 : 1;
  return lines > 0 ? lines - 1 : 0;
}

}  // namespace

PartResult benchSweep(const BenchConfig& config) {
  PartResult result{Table("sweep: the default sweep through `trussmorph sweep` (process start and CSV writing included)",
                          {"jobs", "runs", "repetitions", "wall_s", "cpu_s", "runs_per_s", "status"}),
                    {}};
  const double limit = config.quick ? 60 : 600;
  if (!std::filesystem::exists(config.trussmorph)) {
    result.table.note("MISSING: no trussmorph binary at " + config.trussmorph + "; the sweep part did not run");
    return result;
  }
  if (runCommand({config.trussmorph, "sweep", "--help"}, limit).end != ChildEnd::finished) {
    result.table.note("MISSING: `" + config.trussmorph + " sweep` is not available yet; the sweep part did not run");
    return result;
  }
  const int repetitions = config.quick ? 1 : std::min(config.repetitions, 3);
  for (unsigned jobs : {1u, 2u}) {
    const std::string csv = config.outDir + "/sweep-j" + std::to_string(jobs) + "/runs.csv";
    std::filesystem::create_directories(std::filesystem::path(csv).parent_path());
    std::vector<double> walls;
    std::vector<double> cpus;
    std::string why;
    for (int i = 0; i < repetitions && why.empty(); ++i) {
      const ChildRun run = runCommand(sweepCommand(config, jobs, csv), limit);
      if (run.end == ChildEnd::finished) {
        walls.push_back(run.wallSeconds);
        cpus.push_back(run.cpuSeconds);
      } else {
        why = run.end == ChildEnd::timedOut ? "exceeded " + std::to_string(static_cast<int>(limit)) + " s" : "failed: " + run.error;
      }
    }
    const std::size_t runs = dataLines(csv);
    if (!why.empty() || runs == 0) {
      if (why.empty()) why = "failed: no rows in " + csv;
      if (why.rfind("failed", 0) == 0) result.failures.push_back("sweep -j " + std::to_string(jobs) + ": " + why);
      result.table.add({Cell::integer(jobs), Cell::integer(static_cast<long long>(runs)), Cell::integer(static_cast<long long>(walls.size())),
                        Cell::of(why), Cell::of(""), Cell::of(""), Cell::of(why)});
      continue;
    }
    const Spread wall = spreadOf(walls);
    result.table.add({Cell::integer(jobs), Cell::integer(static_cast<long long>(runs)), Cell::integer(static_cast<long long>(walls.size())),
                      Cell::spread(wall, 3), Cell::spread(spreadOf(cpus), 3), Cell::spread(ratesOf(wall, static_cast<double>(runs)), 1), Cell::of("ok")});
  }
  return result;
}

}  // namespace trussmorph::bench
