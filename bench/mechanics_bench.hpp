// Structural analysis speed: one analysis at 10,000 bars, and the structural check of box plans
// with the reused solver beside the from-scratch one (docs/mechanics.md, "Speed").
//   PartResult r = benchMechanics(config);
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchMechanics(const BenchConfig& config);

}  // namespace trussmorph::bench
