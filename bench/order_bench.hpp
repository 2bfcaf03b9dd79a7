// Part 6: the move orders' plan quality (deterministic, not timed): per order, the distribution
// of cost / matching_cost and of queued moves on the 15 built-in pairs and on random pairs of
// different sizes with random face diagonals; and whether the default is ever worse than the paper.
//   PartResult r = benchOrders(config);   // an unchecked plan or a default worse than paper fails
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchOrders(const BenchConfig& config);

}  // namespace trussmorph::bench
