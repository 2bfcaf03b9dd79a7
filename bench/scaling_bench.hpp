// Part "scaling": #10's quality targets, every dispatch policy side by side in one run — the
// makespan of each built-in pair, the 1k and the 10k box pair for K = 1, 2, 4, ... robots, its
// lower bound and efficiency, and whether the targets hold (docs/simulator.md, "Results").
//   PartResult r = benchScaling(config);   // one row per (pair, policy, K); notes: the targets
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchScaling(const BenchConfig& config);

}  // namespace trussmorph::bench
