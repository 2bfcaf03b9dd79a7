// Part 7: how long the move orders take (#11's scale targets): box pairs of ~1,000 and (not
// --quick) ~10,000 bars; the matching is computed once, then each order runs in fresh children
// (CPU median, peak RSS; the orders part and the tests check their plans), the greedy order (the order before #11) as the
// baseline beside the default and the paper order; and (not --quick) the ~100,000-bar box pair
// planned whole in one child, matching included (the target: < 120 s, < 4 GiB).
//   PartResult r = benchOrderSpeed(config);   // the default order refusing fails the part (the paper's may refuse)
#pragma once

#include "bench/part.hpp"

namespace trussmorph::bench {

PartResult benchOrderSpeed(const BenchConfig& config);

}  // namespace trussmorph::bench
