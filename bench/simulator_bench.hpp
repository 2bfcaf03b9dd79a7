// Part 3: the multi-robot simulator (window dispatch) with K = 1, 4, 16, 64 robots on planned
// generated pairs of about 1,000 and 10,000 bars (100 with --quick).
//   PartResult r = benchSimulator(config);   // wall, events, events/s, makespan per (pair, K)
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchSimulator(const BenchConfig& config);

}  // namespace trussmorph::bench
