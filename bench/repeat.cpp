#include "bench/repeat.hpp"

#include <algorithm>
#include <cstdio>

namespace trussmorph::bench {

std::string Repeated::why() const {
  if (end == ChildEnd::timedOut) {
    char text[48];
    std::snprintf(text, sizeof text, "exceeded %g s", limitSeconds);
    return text;
  }
  return end == ChildEnd::failed ? "failed: " + error : "ok";
}

Repeated repeatInChildren(const std::function<std::vector<double>()>& work, const Budget& budget) {
  Repeated result;
  result.limitSeconds = budget.limitSeconds;
  std::vector<double> walls;
  std::vector<double> cpus;
  double spent = 0;
  while (result.runs < budget.repetitions && (result.runs == 0 || spent < budget.totalSeconds)) {
    ChildRun run = runInChild(work, budget.limitSeconds);
    ++result.runs;
    result.peakRssKiB = std::max(result.peakRssKiB, run.peakRssKiB);
    spent += run.wallSeconds;
    if (run.end != ChildEnd::finished) {
      result.end = run.end;
      result.error = run.error;
      return result;
    }
    if (result.runs == 1) result.values = run.values;
    walls.push_back(run.wallSeconds);
    cpus.push_back(run.cpuSeconds);
  }
  result.wall = spreadOf(walls);
  result.cpu = spreadOf(cpus);
  return result;
}

}  // namespace trussmorph::bench
