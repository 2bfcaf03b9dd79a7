// Part 1: the planner, default (pruned) matcher against the baseline, on built-in and generated
// pairs; checks that both find the same placement and matching cost.
//   PartResult r = benchPlanner(config);   // a mismatch is a failure in r.failures
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchPlanner(const BenchConfig& config);

}  // namespace trussmorph::bench
