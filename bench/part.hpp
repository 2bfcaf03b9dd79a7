// The contract of a benchmark part: what it is given, and the table and failures it hands back.
//   PartResult r = benchEngine(config);
//   r.table.print(std::cout);  for (auto& f : r.failures) ...   // any failure fails the bench
#pragma once

#include <string>
#include <vector>

#include "bench/table.hpp"

namespace trussmorph::bench {

struct BenchConfig {
  bool quick = false;      // smallest sizes and few repetitions, a few seconds in all
  std::string outDir;      // CSV files and scratch files go here
  std::string trussmorph;  // the CLI binary, for the sweep part
  int repetitions = 5;     // per figure; a case may stop earlier when its time budget is spent
};

struct PartResult {
  Table table;
  std::vector<std::string> failures;  // inconsistent answers or broken runs; each fails the bench
};

}  // namespace trussmorph::bench
