// The generated planning pairs the benchmarks scale over: boxes, towers and random polycubes.
//   for (const BenchPair& p : benchPairs(1000)) plan(p.source, p.target, {});
//   // "box": 8x8x2 -> 8x4x4 cubes; "tower": tower-80 -> 2x2x20; "random": 110 cubes, seeds 1 -> 2
#pragma once

#include <string>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::bench {

struct BenchPair {
  std::string family;  // box, tower or random
  int nominalBars = 0;  // the size class: about this many bars in the source
  planning::Structure source;
  planning::Structure target;
  std::string name() const;  // "box-8x8x2->box-8x4x4"
  std::size_t bars() const;  // source bars
};

// The size classes with pairs, ascending: 100, 300, 1,000, 3,000, 10,000.
std::vector<int> nominalSizes();
// One pair per family for a size class (fixed seeds, so always the same bars); throws
// std::invalid_argument for a size not in nominalSizes().
std::vector<BenchPair> benchPairs(int nominalBars);
// The 15 built-in pairs Gi -> Gj, i < j.
std::vector<BenchPair> builtinPairs();

}  // namespace trussmorph::bench
