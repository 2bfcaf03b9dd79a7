// Part 4: runs per second of the default sweep (the demo's: 15 built-in pairs x both policies x
// robots 1, 2, 4, 8) through the trussmorph binary, at -j 1 and -j 2.
//   PartResult r = benchSweep(config);   // says so in its table when `trussmorph sweep` is missing
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchSweep(const BenchConfig& config);

}  // namespace trussmorph::bench
