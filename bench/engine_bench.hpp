// Part 2: the classic hold model on the discrete-event kernel, events per second by queue size.
//   PartResult r = benchEngine(config);   // one row per pending count: 10, 1,000, 100,000
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchEngine(const BenchConfig& config);

}  // namespace trussmorph::bench
