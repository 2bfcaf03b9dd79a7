// Repetitions of one case, each in a fresh child: the spread of its times and its peak memory.
//   Repeated r = repeatInChildren(work, Budget{5, 60, 30});
//   if (r.ok()) table.add({..., Cell::spread(r.wall, 3), Cell::spread(r.cpu, 3)});  else table.note(r.why());
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/child.hpp"
#include "bench/spread.hpp"

namespace trussmorph::bench {

struct Budget {
  int repetitions = 5;        // at most this many runs
  double limitSeconds = 60;   // one run is killed past this ("exceeded")
  double totalSeconds = 30;   // no new run starts once the runs so far took this long (at least one runs)
};

struct Repeated {
  int runs = 0;
  Spread wall;                 // seconds of the work, over the runs
  Spread cpu;                  // CPU seconds of the work, over the runs
  long peakRssKiB = 0;         // the largest over the runs
  std::vector<double> values;  // the first run's values
  ChildEnd end = ChildEnd::finished;
  std::string error;           // failed: what went wrong
  double limitSeconds = 0;

  bool ok() const { return end == ChildEnd::finished; }
  std::string why() const;     // "exceeded 60 s" or "failed: ..."
};

// Stops at the first run that fails or is killed.
Repeated repeatInChildren(const std::function<std::vector<double>()>& work, const Budget& budget);

}  // namespace trussmorph::bench
